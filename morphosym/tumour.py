"""Tumour growth driven by nutrient diffusion (§1.2.3) and the stress-coupled layered tumour (§1.2.5).

The chapter's toy models: a line (1D) or a ball (3D) of tissue in a bath of nutrient, growing in
proportion to its nutrient intake; a necrotic core forms once the nutrient no longer reaches the
centre. Each result is a registered builder returning a :class:`~morphosym.Derivation`. The
independent checks start from the boundary-value problems themselves, solved numerically without the
derived profiles (:mod:`morphosym._nutrient`: Chebyshev collocation with the necrotic boundary found
by root finding, or scipy's ``solve_bvp``), from growth laws integrated with scipy with the phase
switch as an event, and from the full time-dependent problem solved by the method of lines.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from functools import cache
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from . import _nutrient
from ._derivation import Derivation, Step, chapter
from ._derivation import sampled_check as _check
from ._derivation import unevaluated_eq as _eq
from ._numeric import ArrayLike, Constraint, Parameter
from ._numeric import solve_ivp_strict as _solve_ivp
from .symbols import (
    R0,
    S0,
    D,
    L,
    L_h,
    L_n,
    L_t,
    Q,
    S,
    S_of,
    U_b,
    a,
    alpha,
    alpha_h,
    alpha_h_star,
    alpha_n,
    alpha_t,
    b,
    b_cr,
    b_dot,
    b_of,
    gamma,
    gamma_dot,
    gamma_of,
    k,
    kappa,
    l,
    l0,
    l_dot,
    l_of,
    mu,
    n,
    r,
    rho,
    s,
    s_of,
    sigma,
    sigma_star,
    t,
    t_cr,
    u,
    u0,
    u_of,
    x,
)
from .symbols import d as d_wall

__all__ = [
    "LayeredTumour",
    "crossover_time",
    "front_1d",
    "layered",
    "neo_hookean_material",
    "sphere_critical_radius",
    "sphere_growth_rate",
    "sphere_necrotic_radius",
    "timescale_study",
]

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
P_t = Parameter(t, 0, _INF, lower_open=False, meaning="time t >= 0")
P_t_cr = Parameter(t_cr, 0, _INF, lower_open=False, meaning="crossover time t_cr >= 0")
P_alpha = Parameter(alpha, 0, _INF, meaning="elastic stretch alpha > 0")
P_gamma = Parameter(gamma, 0, _INF, meaning="growth stretch gamma > 0")
P_u = Parameter(u, 0, _INF, lower_open=False, meaning="nutrient concentration u >= 0")


def _line_state(length: float, p: Mapping[str, float], phase: int | None = None) -> _nutrient.NutrientState:
    """Numeric quasi-static nutrient on [0, length] for the sample's a and u0 (D = 1, Q = 2 D u0/a²)."""
    return _nutrient.line_nutrient(length, 1.0, 2.0 * p["u0"] / p["a"] ** 2, p["u0"], phase)


def _bvp_line(length: float, D_: float, Q_: float, u0_: float, necrotic: bool) -> Callable[[Any], Any]:
    """scipy ``solve_bvp`` of D u'' = Q on the line: zero flux at 0 (Phase 1), or u = u' = 0 at an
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


# ===================================================================== §1.2.3 the 1D tumour


@chapter.register("1.6")
def nutrient_growth_law() -> Derivation:
    """Growth in proportion to the nutrient intake, ∂t S = κ ∫_0^s u dx (1.6)."""
    relation = sp.Eq(sp.Derivative(S_of(S0, t), t), kappa * sp.Integral(u_of(x, t), (x, 0, s_of(S0, t))))
    return Derivation(
        label="1.6",
        title="Tumour growth driven by the nutrient intake",
        section="1.2.3",
        assumptions=(
            "A line of tumour: centre at S0 = 0, tip at S0 = L0, in a bath of nutrient at concentration u0.",
            "S(S0, t) is the grown (stress-free) reference length of the material in [0, S0], s(S0, t) "
            "its current length; u(x, t) is the line concentration of nutrient.",
            "No compression by the surrounding tissue (α = 1 in this section).",
        ),
        steps=(
            Step(relation, "any region [0, S0] grows in proportion to its nutrient intake", premise=True),
        ),
        result=relation,
        printed=relation,
        verdict="definition",
        note="The left-hand side is the rate of the grown reference length S (not of the current "
        "length s): differentiating in S0 gives (1.7) with its factor α.",
    )


def _run_local_law(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    kappa_ = mpmath.mpf(p["kappa"])
    c1, c2, where = mpmath.mpf(p["c1"]), mpmath.mpf(p["c2"]), mpmath.mpf(p["S0"])

    def growth(X: Any) -> Any:
        return 1 + c1 * X**2

    def stretch(X: Any) -> Any:
        return 1 + c2 * mpmath.sin(X)

    def nutrient(y: Any) -> Any:
        return mpmath.exp(-y / 2) * (1 + y)

    def position(X: Any) -> Any:
        return mpmath.quad(lambda z: stretch(z) * growth(z), [0, X])

    # (1.6): the rate of S at S0 is κ ∫_0^{s(S0)} u; its S0-derivative is the rate of γ
    reference = mpmath.diff(lambda X: kappa_ * mpmath.quad(nutrient, [0, position(X)]), where)
    closed = d.twin.mp(kappa=kappa_, alpha=stretch(where), gamma=growth(where), u=nutrient(position(where)))
    return [closed], [reference]


@chapter.register("1.7")
def local_growth_law() -> Derivation:
    """Local growth law ∂t γ = κ α γ u, from (1.6) differentiated in S0 (1.7)."""
    position = s_of(S0, t)
    intake = kappa * sp.Integral(u_of(x, t), (x, 0, position))
    leibniz = kappa * u_of(position, t) * sp.Derivative(position, S0)
    return Derivation(
        label="1.7",
        title="Local growth law of the tumour",
        section="1.2.3",
        assumptions=(
            "(1.6), with S(S0, t) = ∫_0^S0 γ dS0 the grown reference length.",
            "The geometric stretch is λ = ∂s/∂S0 = α γ (1.17).",
        ),
        steps=(
            Step(
                _eq(S_of(S0, t), sp.Integral(gamma_of(_X, t), (_X, 0, S0))),
                "the grown reference length is the integral of the growth stretch",
                premise=True,
            ),
            Step(_eq(sp.Derivative(position, S0), alpha * gamma_of(S0, t)), "λ = α γ (1.17)", premise=True),
            Step(
                _eq(
                    sp.Derivative(sp.Integral(gamma_of(_X, t), (_X, 0, S0)), t, S0),
                    sp.Derivative(gamma_of(S0, t), t),
                ),
                "∂S0 of the left-hand side of (1.6) is the rate of γ",
            ),
            Step(_eq(sp.Derivative(intake, S0), leibniz), "∂S0 of the right-hand side (Leibniz rule)"),
            Step(
                _eq(leibniz, kappa * alpha * gamma_of(S0, t) * u_of(position, t)),
                "substitute ∂s/∂S0 = α γ",
                using=((sp.Derivative(position, S0), alpha * gamma_of(S0, t)),),
            ),
        ),
        result=sp.Eq(gamma_dot, kappa * alpha * gamma * u),
        printed=sp.Eq(gamma_dot, kappa * alpha * gamma * u),
        verdict="agrees",
        parameters=(P_kappa, P_alpha, P_gamma, P_u),
        checks=(
            _check(
                "mpmath: ∂/∂S0 of κ ∫_0^{s(S0)} u dx (1.6) by numerical differentiation of quad, for "
                "γ = 1 + c1 S0², α = 1 + c2 sin S0, u = e^{-x/2}(1 + x) (30 digits)",
                _run_local_law,
                {"kappa": (0.1, 3.0), "c1": (0.0, 1.0), "c2": (-0.5, 0.5), "S0": (0.1, 2.0)},
                tolerance=1e-20,
                precision="mpmath",
                draws=2,
            ),
        ),
    )


@chapter.register("1.8")
def nutrient_diffusion() -> Derivation:
    """Fick's law with uptake, u_t = D u_ss − Q (1.8)."""
    relation = sp.Eq(sp.Derivative(u_of(s, t), t), D * sp.Derivative(u_of(s, t), (s, 2)) - Q)
    return Derivation(
        label="1.8",
        title="Nutrient diffusion with uptake",
        section="1.2.3",
        assumptions=("Fick's law with a constant sink Q, the nutrient consumed by the tumour.",),
        steps=(Step(relation, "Fick's law of diffusion with a sink term", premise=True),),
        result=relation,
        printed=relation,
        verdict="definition",
        note="Written in the current configuration, with no transport of nutrient by the growing "
        "tissue. Where the nutrient is exhausted the sink must stop (u = 0 in the necrotic core), "
        "which the profiles (1.12) and (1.16) build in.",
    )


_PERMEATION = sp.sqrt(2 * D * u0 / Q)
_PHASE1 = u0 * (s**2 + a**2 - l**2) / a**2
_STEADY = sp.Eq(D * sp.Derivative(u_of(s), (s, 2)), Q)


def _run_phase1_profile(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    D_, u0_ = p["D"], p["u0"]
    a_ = p["a"]
    Q_ = 2 * D_ * u0_ / a_**2
    length = p["l_over_a"] * a_
    where = np.linspace(0.0, 1.5 * length, 13)
    profile = _bvp_line(length, D_, Q_, u0_, necrotic=False)
    return d.twin(s=where, l=length, a=a_, u0=u0_), profile(where)


_LINE_SPACE = {"D": (0.1, 5.0), "u0": (0.1, 5.0), "a": (0.2, 5.0)}


@chapter.register("1.9")
def phase1_nutrient_profile() -> Derivation:
    """Phase 1 nutrient profile u = u0 (s² + a² − l²)/a² for s ≤ l (1.9)."""
    general = Q * s**2 / (2 * D) + u0 - Q * l**2 / (2 * D)
    return Derivation(
        label="1.9",
        title="1D tumour, Phase 1: the quasi-static nutrient profile",
        section="1.2.3",
        assumptions=(
            "Diffusion is much faster than growth: (1.8) is solved at steady state, D u'' = Q.",
            "u(l) = u0 at the front (the bath) and u'(0) = 0 (no flux through the centre).",
            "The permeation length is a = √(2 D u0/Q).",
        ),
        steps=(
            Step(_STEADY, "quasi-static (1.8): u_t negligible on the growth timescale", premise=True),
            Step(
                _eq(u_of(s), general),
                "the even solution (u'(0) = 0) with u(l) = u0",
                ode=(_STEADY, {u_of(l): u0}),
            ),
            Step(
                _eq(sp.Subs(sp.Derivative(general, s), s, 0), 0),
                "zero flux through the centre",
            ),
            Step(_eq(a, _PERMEATION), "definition of the permeation length", premise=True),
            Step(_eq(general, _PHASE1), "write Q/(2D) = u0/a²", using=((a, _PERMEATION),)),
        ),
        result=sp.Eq(u, sp.Piecewise((u0, s > l), (_PHASE1, True))),
        printed=sp.Eq(u, sp.Piecewise((u0, s > l), (_PHASE1, True))),
        verdict="agrees",
        note="The text extraction scrambles the fraction u0/a² and drops the square root of "
        "a = √(2 D u0/Q); the printed profile is as derived. The profile is non-negative only for "
        "l ≤ a (Phase 1): at s = 0 it is u0 (1 − l²/a²).",
        parameters=(P_s, P_l, P_a, P_u0),
        constraints=(Constraint(l <= a, "the Phase 1 profile holds only for l <= a (no necrotic core)"),),
        checks=(
            _check(
                "scipy solve_bvp of D u'' = Q, u'(0) = 0, u(l) = u0 (Q from a = √(2 D u0/Q))",
                _run_phase1_profile,
                {**_LINE_SPACE, "l_over_a": (0.05, 1.0)},
                extra=({"D": 1.0, "u0": 1.0, "a": 1.0, "l_over_a": 1.0},),
            ),
        ),
    )


def _run_permeation(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    D_, Q_, u0_ = p["D"], p["Q"], p["u0"]

    def centre(length: float) -> float:
        return float(_nutrient.line_nutrient(length, D_, Q_, u0_, phase=1).values[-1])

    high = 1.0
    while centre(high) > 0:
        high *= 2.0
    return d.twin(D=D_, Q=Q_, u0=u0_), _nutrient._root(centre, 1e-12 * high, high)


@chapter.register("1.9a")
def permeation_length() -> Derivation:
    """Permeation length a = √(2 D u0/Q): the longest tumour the nutrient still reaches (1.9a)."""
    centre = u0 - Q * l**2 / (2 * D)
    return Derivation(
        label="1.9a",
        title="1D tumour: the permeation length of the nutrient",
        section="1.2.3",
        assumptions=("The Phase 1 profile (1.9) before a is named: u = u0 + Q (s² − l²)/(2D).",),
        steps=(
            Step(_eq(u_of(0), centre), "the profile at the centre", premise=True),
            Step(_eq(l, _PERMEATION), "u(0) vanishes at l = √(2 D u0/Q)", solves=sp.Eq(centre, 0)),
        ),
        result=sp.Eq(a, _PERMEATION),
        printed=sp.Eq(a, _PERMEATION),
        verdict="agrees",
        note="The text extraction drops the square root and the subscript of u0. For l > a the Phase "
        "1 solution would be negative at the centre: a necrotic core forms (Phase 2).",
        parameters=(P_D, P_Q, P_u0),
        checks=(
            _check(
                "brentq on l of the numeric Phase 1 BVP (Chebyshev collocation): u(0; l) = 0",
                _run_permeation,
                {"D": (0.1, 5.0), "Q": (0.1, 5.0), "u0": (0.1, 5.0)},
            ),
        ),
    )


_VELOCITY1 = kappa * u0 / a**2 * (S**3 / 3 + (a**2 - l**2) * S)


def _run_velocity1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from scipy.integrate import quad

    length = p["l_over_a"] * p["a"]
    state = _line_state(length, p, phase=1)
    where = p["S_over_l"] * length * np.linspace(0.2, 1.0, 5)
    reference = [p["kappa"] * quad(state, 0.0, w, epsabs=0, epsrel=1e-13)[0] for w in where]
    return d.twin(S=where, l=length, a=p["a"], kappa=p["kappa"], u0=p["u0"]), reference


_FRONT_SPACE = {"a": (0.2, 5.0), "kappa": (0.1, 3.0), "u0": (0.1, 3.0)}


@chapter.register("1.10")
def phase1_material_velocity() -> Derivation:
    """Phase 1 growth ∂t S = κ u0/a² (S³/3 + (a² − l²) S) (1.10)."""
    return Derivation(
        label="1.10",
        title="1D tumour, Phase 1: growth of the material below S",
        section="1.2.3",
        assumptions=("(1.6) with the Phase 1 profile (1.9); α = 1, so S and s coincide.",),
        steps=(
            Step(_eq(s, S), "no compression (α = 1): the current and grown lengths coincide", premise=True),
            Step(
                _eq(kappa * sp.Integral(_PHASE1.subs(s, x), (x, 0, S)), _VELOCITY1),
                "integrate the profile (1.9) over [0, S]",
            ),
        ),
        result=sp.Eq(sp.Derivative(S_of(S0, t), t), _VELOCITY1),
        printed=sp.Eq(sp.Derivative(S_of(S0, t), t), _VELOCITY1),
        verdict="agrees",
        note="The extraction scatters the exponents and the fraction κ u0/a²; the printed form is "
        "as derived.",
        parameters=(P_S, P_l, P_a, P_kappa, P_u0),
        constraints=(
            Constraint(S <= l, "the material point lies inside the tumour: S <= l"),
            Constraint(l <= a, "the Phase 1 law holds only for l <= a (no necrotic core)"),
        ),
        checks=(
            _check(
                "scipy quad of κ u over [0, S], u from the numeric Phase 1 BVP (Chebyshev collocation)",
                _run_velocity1,
                {**_FRONT_SPACE, "l_over_a": (0.05, 1.0), "S_over_l": (0.05, 1.0)},
            ),
        ),
    )


_FRONT1 = kappa * u0 * l * (1 - 2 * l**2 / (3 * a**2))


def _run_front1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    lengths = p["a"] * np.linspace(0.05, p["l_over_a"], 6)
    reference = [p["kappa"] * _line_state(x_, p, phase=1).intake for x_ in lengths]
    return d.twin(l=lengths, a=p["a"], kappa=p["kappa"], u0=p["u0"]), reference


@chapter.register("1.11")
def phase1_front_law() -> Derivation:
    """Phase 1 front law ∂t l = κ u0 l (1 − 2 l²/(3 a²)) (1.11)."""
    return Derivation(
        label="1.11",
        title="1D tumour, Phase 1: the front law",
        section="1.2.3",
        assumptions=("(1.10) at the front, S = l.",),
        steps=(Step(_eq(_VELOCITY1.subs(S, l), _FRONT1), "specialise (1.10) to S = l"),),
        result=sp.Eq(l_dot, _FRONT1),
        printed=sp.Eq(l_dot, _FRONT1),
        verdict="agrees",
        parameters=(P_l, P_a, P_kappa, P_u0),
        constraints=(Constraint(l <= a, "the Phase 1 front law holds only for l <= a"),),
        checks=(
            _check(
                "κ ∫_0^l u, u from the numeric Phase 1 BVP (Chebyshev collocation, Clenshaw-Curtis)",
                _run_front1,
                {**_FRONT_SPACE, "l_over_a": (0.1, 1.0)},
            ),
        ),
    )


_GROWTH = sp.exp(kappa * u0 * t)
_SOLUTION1 = l0 * _GROWTH / sp.sqrt(1 + 2 * l0**2 * (_GROWTH**2 - 1) / (3 * a**2))
_T_CR = sp.log((3 * a**2 - 2 * l0**2) / l0**2) / (2 * kappa * u0)


def _front_simulation(
    p: Mapping[str, float], t_end: float | None = None
) -> tuple[float, Callable[[Any], Any]]:
    """The quasi-static front: l̇ = κ ∫_0^l u with u from the numeric nutrient BVP at every instant;
    Phase 1 until the event l = a, Phase 2 after. Returns the event time and l(t)."""
    a_, rate = p["a"], p["kappa"]
    start = p["l0_over_a"] * a_

    def phase1(_: float, y: np.ndarray) -> list[float]:
        return [rate * _line_state(float(y[0]), p, phase=1).intake]

    def phase2(_: float, y: np.ndarray) -> list[float]:
        return [rate * _line_state(float(y[0]), p, phase=2).intake]

    def reaches(_: float, y: np.ndarray) -> float:
        return float(y[0]) - a_

    reaches.terminal = True  # type: ignore[attr-defined]
    first = _solve_ivp(phase1, (0.0, 1e6), [start], events=reaches, dense_output=True)
    switch = float(first.t_events[0][0])
    end = switch + 1.0 if t_end is None else max(t_end, switch)
    second = _solve_ivp(phase2, (switch, end), [a_], dense_output=True)

    def front(time: Any) -> Any:
        time = np.asarray(time, dtype=float)
        return np.where(
            time <= switch, first.sol(np.minimum(time, switch))[0], second.sol(np.maximum(time, switch))[0]
        )

    return switch, front


def _run_solution1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    switch, front = _front_simulation(p)
    times = switch * np.linspace(0.0, 0.999, 9)  # inside Phase 1 whatever the event's round-off
    return d.twin(t=times, l0=p["l0_over_a"] * p["a"], a=p["a"], kappa=p["kappa"], u0=p["u0"]), front(times)


_START_SPACE = {**_FRONT_SPACE, "l0_over_a": (0.02, 0.95)}


@chapter.register("1.11a")
def phase1_front_solution() -> Derivation:
    """Phase 1 front l(t) = l0 e^{κu0t}/√(1 + 2 l0² (e^{2κu0t} − 1)/(3a²)), from l(0) = l0 < a (1.11a)."""
    w = sp.Function("w", positive=True)
    bernoulli = sp.Eq(sp.Derivative(w(t), t), -2 * kappa * u0 * w(t) + 4 * kappa * u0 / (3 * a**2))
    w_solution = 2 / (3 * a**2) + (1 / l0**2 - 2 / (3 * a**2)) * sp.exp(-2 * kappa * u0 * t)
    ode = sp.Eq(sp.Derivative(l_of(t), t), _FRONT1.subs(l, l_of(t)))
    return Derivation(
        label="1.11a",
        title="1D tumour, Phase 1: the front in closed form",
        section="1.2.3",
        assumptions=("(1.11) from l(0) = l0 < a, until the front reaches a.",),
        steps=(
            Step(
                _eq(sp.Derivative(l_of(t) ** -2, t).doit(), -2 * _FRONT1.subs(l, l_of(t)) / l_of(t) ** 3),
                "(1.11) is a Bernoulli equation: w = l⁻² turns it linear",
                using=((sp.Derivative(l_of(t), t), _FRONT1.subs(l, l_of(t))),),
            ),
            Step(
                _eq(w(t), w_solution),
                "the linear equation ẇ = −2κu0 w + 4κu0/(3a²) from w(0) = l0⁻²",
                ode=(bernoulli, {w(0): 1 / l0**2}),
            ),
            Step(_eq(l_of(t), _SOLUTION1), "l = w^(−1/2), solving (1.11)", ode=(ode, {l_of(0): l0})),
        ),
        result=sp.Eq(l, _SOLUTION1),
        printed=sp.Eq(l_dot, _FRONT1),
        verdict="agrees",
        agreement=lambda result, printed: sp.checkodesol(ode, sp.Eq(l_of(t), result.rhs))[0],
        note="Not printed in the chapter, which gives only the ODE (1.11); derived here as a "
        "reference solution. It solves (1.11) (the agreement checked) and holds until t_cr (1.14a).",
        parameters=(P_t, P_l0, P_a, P_kappa, P_u0),
        constraints=(
            Constraint(l0 < a, "Phase 1 starts below the permeation length: l0 must be < a"),
            Constraint(
                t <= _T_CR * (1 + _SLACK),
                "the Phase 1 solution holds only until t_cr (when l reaches a); use (1.14) or front_1d after",
            ),
        ),
        checks=(
            _check(
                "scipy solve_ivp of l̇ = κ ∫_0^l u, u from the numeric BVP at every instant, stopped by "
                "the event l = a",
                _run_solution1,
                _START_SPACE,
            ),
        ),
    )


def _run_exponential(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    _, front = _front_simulation(p)
    times = np.log(10.0) / (p["kappa"] * p["u0"]) * np.linspace(0.0, 1.0, 7)  # grows tenfold
    closed = d.twin(t=times, l0=p["l0_over_a"] * p["a"], kappa=p["kappa"], u0=p["u0"])
    return closed, front(times)


@chapter.register("1.11b")
def phase1_exponential_growth() -> Derivation:
    """Phase 1 grows exponentially, l ≈ l0 e^{κ u0 t}, only while l ≪ a (1.11b)."""
    return Derivation(
        label="1.11b",
        title="1D tumour, Phase 1: exponential growth while l ≪ a",
        section="1.2.3",
        assumptions=("The closed form (1.11a); the claim below (1.11) that Phase 1 grows exponentially.",),
        steps=(
            Step(
                _eq(sp.Limit(_SOLUTION1, a, sp.oo), l0 * _GROWTH),
                "far below the permeation length (a → ∞ at fixed l0, t) the growth is exponential",
            ),
            Step(
                _eq(sp.Limit(_FRONT1 / l, l, 0), kappa * u0),
                "equivalently the specific rate l̇/l of (1.11) tends to κ u0 as l/a → 0",
            ),
            Step(
                _eq(_FRONT1.subs(l, a) / a, kappa * u0 / 3),
                "but at l = a the specific rate has fallen to κ u0/3",
            ),
        ),
        result=sp.Eq(l, l0 * _GROWTH),
        printed=sp.Eq(l, l0 * _GROWTH),
        verdict="agrees",
        note="The chapter's 'Eq. (1.11) indicates an exponential growth in Phase 1' holds only in the "
        "limit l ≪ a, with relative error about l²/(3a²); near the crossover Phase 1 grows at a third "
        "of the exponential rate, so the whole of Phase 1 is not exponential.",
        parameters=(P_t, P_l0, P_kappa, P_u0),
        checks=(
            _check(
                "scipy solve_ivp of l̇ = κ ∫_0^l u with the numeric BVP, l0/a ≤ 1e-4, over a tenfold growth",
                _run_exponential,
                {**_FRONT_SPACE, "l0_over_a": (1e-5, 1e-4)},
                tolerance=1e-5,
            ),
        ),
    )


_PHASE2 = u0 * (x - (l - a)) ** 2 / a**2


def _run_phase2_profile(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    D_, u0_, a_ = p["D"], p["u0"], p["a"]
    Q_ = 2 * D_ * u0_ / a_**2
    length = p["l_over_a"] * a_
    where = np.linspace(0.0, 1.3 * length, 14)
    profile = _bvp_line(length, D_, Q_, u0_, necrotic=True)
    return d.twin(x=where, l=length, a=a_, u0=u0_), profile(where)


@chapter.register("1.12")
def phase2_nutrient_profile() -> Derivation:
    """Phase 2 nutrient profile u = u0 (x − (l − a))²/a² on [l − a, l], 0 in the necrotic core (1.12)."""
    quadratic = Q * (x - rho) ** 2 / (2 * D)
    steady = sp.Eq(D * sp.Derivative(u_of(x), (x, 2)), Q)
    return Derivation(
        label="1.12",
        title="1D tumour, Phase 2: the nutrient profile with a necrotic core",
        section="1.2.3",
        assumptions=(
            "l > a: the nutrient no longer reaches the centre; u = 0 in the necrotic core x < ρ.",
            "Quasi-static D u'' = Q where u > 0, u(l) = u0.",
            "At the necrotic boundary ρ: u(ρ) = 0 and zero flux u'(ρ) = 0 (the flux −D u' is "
            "continuous and vanishes in the core); u(ρ) = 0 alone would leave ρ undetermined.",
        ),
        steps=(
            Step(steady, "quasi-static (1.8) in the living rim", premise=True),
            Step(_eq(u_of(x), quadratic), "u(ρ) = 0 with zero flux there", ode=(steady, {u_of(rho): 0})),
            Step(
                _eq(sp.Subs(sp.Derivative(quadratic, x), x, rho), 0),
                "zero flux at the necrotic boundary",
            ),
            Step(
                _eq(rho, l - _PERMEATION),
                "u(l) = u0 places the boundary one permeation length behind the front",
                solves=sp.Eq(quadratic.subs(x, l), u0),
            ),
            Step(
                _eq(quadratic.subs(rho, l - a), _PHASE2),
                "with ρ = l − a and Q/(2D) = u0/a²",
                using=((a, _PERMEATION),),
            ),
        ),
        result=sp.Eq(u, sp.Piecewise((u0, x > l), (_PHASE2, x >= l - a), (0, True))),
        printed=sp.Eq(u, sp.Piecewise((u0, x > l), (_PHASE2, x >= l - a), (0, True))),
        verdict="agrees",
        note="The chapter names the conditions u(l) = u0 and u(l − a) = 0; these fix the quadratic "
        "only once the width a is given. The width follows from the zero-flux condition u'(l − a) = 0 "
        "(the chapter's 'u is C¹ by construction'). The extraction scrambles the fraction u0/a².",
        parameters=(P_x, P_l, P_a, P_u0),
        constraints=(Constraint(l >= a, "the Phase 2 profile holds only for l >= a (a necrotic core)"),),
        checks=(
            _check(
                "scipy solve_bvp of D u'' = Q with u = u' = 0 at a free necrotic boundary (an unknown "
                "parameter) and u(l) = u0",
                _run_phase2_profile,
                {**_LINE_SPACE, "l_over_a": (1.05, 5.0)},
            ),
        ),
    )


def _run_profiles_meet(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    D_, u0_, a_ = p["D"], p["u0"], p["a"]
    Q_ = 2 * D_ * u0_ / a_**2
    where = np.linspace(0.0, 1.2 * a_, 13)
    first = _bvp_line(a_, D_, Q_, u0_, necrotic=False)(where)
    second = _bvp_line(a_, D_, Q_, u0_, necrotic=True)(where)
    closed = d.twin(s=where, a=a_, u0=u0_)
    return np.concatenate((closed, closed)), np.concatenate((first, second))


@chapter.register("1.12a")
def profiles_meet() -> Derivation:
    """At l = a the Phase 1 and Phase 2 profiles coincide, u = u0 s²/a² (1.12a)."""
    meeting = u0 * s**2 / a**2
    return Derivation(
        label="1.12a",
        title="1D tumour: the two profiles coincide at l = a",
        section="1.2.3",
        assumptions=("(1.9) and (1.12) at the crossover l = a.",),
        steps=(
            Step(_eq(_PHASE1.subs(l, a), meeting), "(1.9) at l = a"),
            Step(_eq(_PHASE2.subs({l: a, x: s}), meeting), "(1.12) at l = a: the core has zero width"),
        ),
        result=sp.Eq(u, sp.Piecewise((u0, s > a), (meeting, True))),
        printed=sp.Eq(u, sp.Piecewise((u0, s > a), (meeting, True))),
        verdict="agrees",
        note="The chapter's 'the profiles (1.9) and (1.12) are identical when l = a'.",
        parameters=(P_s, P_a, P_u0),
        checks=(
            _check(
                "scipy solve_bvp at l = a, both as the Phase 1 problem (zero flux at 0) and as the Phase 2 "
                "free-boundary problem",
                _run_profiles_meet,
                _LINE_SPACE,
            ),
        ),
    )


def _run_front2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    lengths = p["a"] * np.linspace(1.0 + 1e-6, p["l_over_a"], 5)
    reference = [p["kappa"] * _line_state(x_, p, phase=2).intake for x_ in lengths]
    return d.twin(a=p["a"], kappa=p["kappa"], u0=p["u0"]) * np.ones(lengths.size), reference


@chapter.register("1.13")
def phase2_front_law() -> Derivation:
    """Phase 2 front law ∂t l = κ u0 a/3, independent of l (1.13)."""
    return Derivation(
        label="1.13",
        title="1D tumour, Phase 2: the front law",
        section="1.2.3",
        assumptions=("(1.6) at the front with the Phase 2 profile (1.12).",),
        steps=(
            Step(
                _eq(kappa * sp.Integral(_PHASE2, (x, l - a, l)), kappa * u0 * a / 3),
                "only the living rim [l − a, l] takes up nutrient",
            ),
        ),
        result=sp.Eq(l_dot, kappa * u0 * a / 3),
        printed=sp.Eq(l_dot, kappa * u0 * a / 3),
        verdict="agrees",
        parameters=(P_a, P_kappa, P_u0),
        checks=(
            _check(
                "κ ∫_0^l u, u from the numeric free-boundary BVP (Chebyshev collocation, brentq on the flux)",
                _run_front2,
                {**_FRONT_SPACE, "l_over_a": (1.1, 6.0)},
            ),
        ),
    )


_SOLUTION2 = a + kappa * u0 * a * (t - t_cr) / 3


def _run_solution2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    def phase2(_: float, y: np.ndarray) -> list[float]:
        return [p["kappa"] * _line_state(float(y[0]), p, phase=2).intake]

    times = p["t_cr"] + np.linspace(0.0, p["T"], 7)
    numeric = _solve_ivp(phase2, (times[0], times[-1]), [p["a"]], t_eval=times)
    return d.twin(t=times, t_cr=p["t_cr"], a=p["a"], kappa=p["kappa"], u0=p["u0"]), numeric.y[0]


@chapter.register("1.14")
def phase2_front_solution() -> Derivation:
    """Phase 2 front l(t) = a + κ u0 a (t − t_cr)/3: linear growth (1.14)."""
    return Derivation(
        label="1.14",
        title="1D tumour, Phase 2: linear growth of the front",
        section="1.2.3",
        assumptions=("(1.13) from l(t_cr) = a.",),
        steps=(
            Step(
                _eq(l_of(t), _SOLUTION2),
                "integrate (1.13) from the crossover",
                ode=(sp.Eq(sp.Derivative(l_of(t), t), kappa * u0 * a / 3), {l_of(t_cr): a}),
            ),
        ),
        result=sp.Eq(l, _SOLUTION2),
        printed=sp.Eq(l, _SOLUTION2),
        verdict="agrees",
        note="Phase 2 is exactly linear in the quasi-static model (not only asymptotically).",
        parameters=(P_t, P_t_cr, P_a, P_kappa, P_u0),
        constraints=(Constraint(t >= t_cr, "the Phase 2 law holds only after the crossover: t >= t_cr"),),
        checks=(
            _check(
                "scipy solve_ivp of l̇ = κ ∫_0^l u from l(t_cr) = a, u from the numeric free-boundary BVP",
                _run_solution2,
                {**_FRONT_SPACE, "t_cr": (0.0, 5.0), "T": (0.1, 10.0)},
            ),
        ),
    )


def _run_crossover(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    switch, _ = _front_simulation(p)
    return d.twin(l0=p["l0_over_a"] * p["a"], a=p["a"], kappa=p["kappa"], u0=p["u0"]), switch


@chapter.register("1.14a")
def crossover() -> Derivation:
    """Crossover time t_cr = ln((3a² − 2 l0²)/l0²)/(2 κ u0), when the Phase 1 front reaches a (1.14a)."""
    return Derivation(
        label="1.14a",
        title="1D tumour: the crossover time t_cr",
        section="1.2.3",
        assumptions=(
            "(1.11a) from l0 < a; t_cr is 'the time at which the exponential growth ... reaches l = a'.",
        ),
        steps=(
            Step(
                _eq(t_cr, _T_CR),
                "solve l(t_cr) = a with (1.11a)",
                solves=sp.Eq(_SOLUTION1.subs(t, t_cr), a),
            ),
            Step(_eq(_T_CR.subs(l0, a), 0), "a tumour starting at l0 = a crosses at once"),
        ),
        result=sp.Eq(t_cr, _T_CR),
        printed=sp.Eq(l_of(t_cr), a),
        verdict="agrees",
        agreement=lambda result, printed: sp.simplify(_SOLUTION1.subs(t, result.rhs) - printed.rhs) == 0,
        note="The chapter defines t_cr in words only; the closed form is derived here. For l0 ≪ a, "
        "t_cr ≈ ln(3a²/l0²)/(2κu0), later than the pure exponential's ln(a/l0)/(κu0) by ln 3/(2κu0).",
        parameters=(P_l0, P_a, P_kappa, P_u0),
        constraints=(Constraint(l0 < a, "Phase 1 starts below the permeation length: l0 must be < a"),),
        checks=(
            _check(
                "the event l = a of scipy solve_ivp of l̇ = κ ∫_0^l u (numeric BVP at every instant)",
                _run_crossover,
                _START_SPACE,
            ),
        ),
    )


_FRONT_BOTH = sp.Piecewise((_SOLUTION1, t <= _T_CR), (_SOLUTION2.subs(t_cr, _T_CR), True))


def _run_front_both(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    switch, front = _front_simulation(p, t_end=None)
    times = np.linspace(0.0, switch + 1.0, 13)
    closed = d.twin(t=times, l0=p["l0_over_a"] * p["a"], a=p["a"], kappa=p["kappa"], u0=p["u0"])
    return closed, front(times)


@chapter.register("1.14b")
def front_both_phases() -> Derivation:
    """The 1D front across both phases: (1.11a) until t_cr, then the linear law (1.14) (1.14b)."""
    return Derivation(
        label="1.14b",
        title="1D tumour: the front across both phases",
        section="1.2.3",
        assumptions=("l(0) = l0 < a; Phase 1 (1.11a) until t_cr (1.14a), Phase 2 (1.14) after.",),
        steps=(
            Step(
                _eq(_SOLUTION1.subs(t, _T_CR), a),
                "the Phase 1 branch reaches a at t_cr",
                spot={l0: (0.05, 0.95), a: (1.0, 1.0)},
            ),
            Step(
                _eq(_SOLUTION2.subs({t_cr: _T_CR, t: _T_CR}), a), "the Phase 2 branch starts from a at t_cr"
            ),
        ),
        result=sp.Eq(l, _FRONT_BOTH),
        printed=sp.Eq(l, _SOLUTION2),
        verdict="agrees",
        agreement=lambda result, printed: (
            sp.simplify(result.rhs.args[1][0] - printed.rhs.subs(t_cr, _T_CR)) == 0
        ),
        note="Assembled from (1.11a), (1.14a) and (1.14), whose printed parts agree. Exponential only "
        "while l ≪ a (1.11b); exactly linear after t_cr. The front is C¹ at t_cr (1.14c).",
        parameters=(P_t, P_l0, P_a, P_kappa, P_u0),
        constraints=(Constraint(l0 < a, "Phase 1 starts below the permeation length: l0 must be < a"),),
        checks=(
            _check(
                "scipy solve_ivp of l̇ = κ ∫_0^l u with the numeric BVP at every instant, the phase "
                "switched by the event l = a",
                _run_front_both,
                _START_SPACE,
            ),
        ),
    )


def _run_speed_at_crossover(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    a_ = p["a"]
    below = p["kappa"] * _line_state(a_, p, phase=1).intake
    above = p["kappa"] * _line_state(a_ * (1 + 1e-12), p, phase=2).intake
    closed = d.twin(a=a_, kappa=p["kappa"], u0=p["u0"])
    return [closed, closed], [below, above]


@chapter.register("1.14c")
def speed_at_crossover() -> Derivation:
    """At l = a the front speed is continuous, κ u0 a/3; its acceleration jumps to 0 (1.14c)."""
    acceleration1 = sp.diff(_FRONT1, l) * _FRONT1
    return Derivation(
        label="1.14c",
        title="1D tumour: what happens at l = a",
        section="1.2.3",
        assumptions=("(1.11) and (1.13) at l = a; the profiles meet there (1.12a).",),
        steps=(
            Step(_eq(_FRONT1.subs(l, a), kappa * u0 * a / 3), "the Phase 1 speed at l = a"),
            Step(
                _eq(acceleration1.subs(l, a), -((kappa * u0) ** 2) * a / 3),
                "Phase 1 acceleration l̈ = f'(l) f(l) at l = a",
            ),
            Step(_eq(sp.diff(kappa * u0 * a / 3, l), 0), "Phase 2 acceleration: zero"),
        ),
        result=sp.Eq(l_dot, kappa * u0 * a / 3),
        printed=sp.Eq(l_dot, kappa * u0 * a / 3),
        verdict="agrees",
        note="The front speed and the profile u are continuous at l = a, so l(t) is C¹; the "
        "acceleration jumps from −(κu0)² a/3 to 0, so l(t) is not C².",
        parameters=(P_a, P_kappa, P_u0),
        checks=(
            _check(
                "κ ∫ u from the numeric BVP at l = a: the Phase 1 problem and the free-boundary problem",
                _run_speed_at_crossover,
                _FRONT_SPACE,
            ),
        ),
    )


# ===================================================================== §1.2.3 the spherical tumour
P_k = Parameter(k, 0, _INF, meaning="growth rate per unit nutrient k > 0")
P_Ub = Parameter(U_b, 0, _INF, meaning="bath concentration Ub > 0")
P_b = Parameter(b, 0, _INF, meaning="tumour radius b > 0")
P_r = Parameter(r, 0, _INF, lower_open=False, meaning="radius r >= 0")
P_rho = Parameter(rho, 0, _INF, lower_open=False, meaning="necrotic radius rho >= 0")

_B_CR = sp.sqrt(6 * D * U_b / Q)
_RIM_LIMIT = sp.sqrt(2 * D * U_b / Q)
_A_SPH, _B_SPH = sp.symbols("A B", real=True)
_GENERAL_SPH = Q * r**2 / (6 * D) + _A_SPH + _B_SPH / r
_STEADY_SPH = sp.Eq(D / r**2 * sp.Derivative(r**2 * sp.Derivative(u_of(r), r), r), Q)
_SMALL = U_b - Q * (b**2 - r**2) / (6 * D)
_NECROTIC = Q * (r - rho) ** 2 * (r + 2 * rho) / (6 * D * r)
_beta = sp.Symbol("beta", positive=True)  # (b_cr/b)², in (0, 1) when a core exists
_xi = sp.Symbol("xi", positive=True)  # ρ/b
_ROOT = sp.Rational(1, 2) + sp.cos((sp.pi + sp.acos(1 - 2 * _beta)) / 3)
_RHO = b * _ROOT.subs(_beta, _B_CR**2 / b**2)
_RATE_SMALL = k * U_b * b * (1 - 2 * b**2 / (3 * _B_CR**2))
_RATE_CORE = k * Q / (18 * D) * (b**3 - 9 * b * rho**2 + 8 * rho**3 + 6 * rho**3 * sp.log(b / rho))
_RATE = sp.Piecewise((_RATE_SMALL, b <= _B_CR), (_RATE_CORE.subs(rho, _RHO), True))
_SPHERE_SPACE = {"D": (0.1, 5.0), "Q": (0.1, 5.0), "U_b": (0.1, 5.0)}


def _scale(p: Mapping[str, float]) -> float:
    """√(6 D Ub/Q) of a sample: the unit in which its radii are drawn (b_over_bcr, b0_over_bcr)."""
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
    """scipy ``solve_bvp`` of D (r² u')'/r² = Q in the ball: regular at the centre (the singular term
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
        label="1.15",
        title="Spherical tumour: growth proportional to the nutrient",
        section="1.2.3",
        assumptions=(
            "r(R0, t) is the current radius of the material at initial radius R0; b(t) the tumour's radius.",
            "Growth is exponential at a rate proportional to the local nutrient concentration.",
        ),
        steps=(
            Step(law, "exponential growth proportional to the nutrient", premise=True),
            Step(
                sp.Eq(sp.Derivative(s_of(R0, t), R0), gamma_of(R0, t)),
                "∂r/∂R0 = γ: radial growth",
                premise=True,
            ),
        ),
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
        label="1.16",
        title="Spherical tumour: nutrient diffusion with uptake",
        section="1.2.3",
        assumptions=(
            "Radially symmetric nutrient; constant diffusion coefficient D and uptake Q.",
            "u(b, t) = Ub.",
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
    """Nutrient in a small sphere, u = Ub − Q (b² − r²)/(6D), regime (i) of Fig 1.3 (1.16a)."""
    return Derivation(
        label="1.16a",
        title="Spherical tumour: the nutrient profile while it reaches the centre",
        section="1.2.3",
        assumptions=(
            "Quasi-static (1.16): D (r² u')'/r² = Q.",
            "u(b) = Ub and 0 <= u(0) < ∞ (b small enough: no necrotic core).",
        ),
        steps=(
            Step(_STEADY_SPH, "quasi-static (1.16)", premise=True),
            Step(sp.Eq(u_of(r), _GENERAL_SPH), "the general radial solution", ode=(_STEADY_SPH, {})),
            Step(_eq(_B_SPH, 0), "u(0) finite removes the B/r term", premise=True),
            Step(
                _eq(_A_SPH, U_b - Q * b**2 / (6 * D)),
                "u(b) = Ub",
                solves=sp.Eq(_GENERAL_SPH.subs({_B_SPH: 0, r: b}), U_b),
            ),
            Step(_eq(_GENERAL_SPH.subs({_B_SPH: 0, _A_SPH: U_b - Q * b**2 / (6 * D)}), _SMALL), "collect"),
        ),
        result=sp.Eq(u, _SMALL),
        printed=sp.Eq(u_of(0), U_b - Q * b**2 / (6 * D)),
        verdict="agrees",
        agreement=lambda result, printed: sp.simplify(result.rhs.subs(r, 0) - printed.rhs) == 0,
        note="The chapter draws this profile (Fig 1.3 (i)) without a formula; derived here. Its "
        "centre value Ub − Q b²/(6D) is the chapter's 0 <= u(0) while b <= b_cr (1.16b).",
        parameters=(P_r, P_b, P_D, P_Q, P_Ub),
        constraints=(
            Constraint(r <= b, "the profile lives inside the tumour: r <= b"),
            Constraint(
                b <= _B_CR * (1 + _SLACK),
                "this profile holds only for b <= b_cr = sqrt(6 D Ub/Q) (no necrotic core)",
            ),
        ),
        checks=(
            _check(
                "scipy solve_bvp of D (r² u')'/r² = Q with its singular term at r = 0, u(b) = Ub",
                _run_sphere_small,
                {**_SPHERE_SPACE, "b_over_bcr": (0.05, 1.0)},
            ),
        ),
    )


def _run_critical(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    return d.twin(D=p["D"], Q=p["Q"], U_b=p["U_b"]), _critical(p)


@chapter.register("1.16b")
def critical_radius() -> Derivation:
    """Critical radius b_cr = √(6 D Ub/Q) at which u(0) = 0, regime (ii) of Fig 1.3 (1.16b)."""
    centre = _SMALL.subs(r, 0)
    return Derivation(
        label="1.16b",
        title="Spherical tumour: the critical radius b_cr",
        section="1.2.3",
        assumptions=("The regular profile (1.16a); 'for some b_cr the diffusion will satisfy u(0) = 0'.",),
        steps=(
            Step(_eq(sp.Subs(_SMALL, r, 0), centre), "(1.16a) at the centre"),
            Step(_eq(b, _B_CR), "u(0) = 0", solves=sp.Eq(centre, 0)),
            Step(_eq(_SMALL.subs(b, _B_CR), Q * r**2 / (6 * D)), "the critical profile u = Q r²/(6D)"),
        ),
        result=sp.Eq(b_cr, _B_CR),
        printed=sp.Eq(u_of(0), 0),
        verdict="agrees",
        agreement=lambda result, printed: sp.simplify(_SMALL.subs({r: 0, b: result.rhs})) == printed.rhs,
        note="The chapter names b_cr without a formula; b_cr = √3 times the 1D permeation length √(2DUb/Q).",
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
    return Derivation(
        label="1.16c",
        title="Spherical tumour: the nutrient profile around a necrotic core",
        section="1.2.3",
        assumptions=(
            "b > b_cr: the nutrient is exhausted inside a necrotic core r < ρ = b − a, where u = 0.",
            "At r = ρ: u(ρ) = 0, and zero flux u'(ρ) = 0, since the flux −D u' is continuous and vanishes "
            "in the core. u(ρ) = 0 alone leaves ρ, hence a, undetermined: with u(b) = Ub the second "
            "condition is what fixes the rim width a.",
        ),
        steps=(
            Step(_STEADY_SPH, "quasi-static (1.16) in the living rim", premise=True),
            Step(
                sp.Eq(u_of(r), _NECROTIC),
                "the radial solution with u(ρ) = 0",
                ode=(_STEADY_SPH, {u_of(rho): 0}),
            ),
            Step(_eq(sp.Subs(sp.Derivative(_NECROTIC, r), r, rho), 0), "zero flux into the core"),
            Step(
                _eq(
                    _NECROTIC,
                    _GENERAL_SPH.subs({_A_SPH: -Q * rho**2 / (2 * D), _B_SPH: Q * rho**3 / (3 * D)}),
                ),
                "the constants A = −Qρ²/(2D), B = Qρ³/(3D) of the general solution",
            ),
        ),
        result=sp.Eq(u, _NECROTIC),
        printed=sp.Eq(u_of(rho), 0),
        verdict="agrees",
        agreement=lambda result, printed: result.rhs.subs(r, rho) == printed.rhs,
        note="The chapter gives only u(b − a) = 0 'where a > 0 is the penetration length'. That condition "
        "is right but incomplete: the zero-flux condition u'(b − a) = 0 is also needed, and a is not a "
        "constant: it depends on b (1.16d, 1.16e).",
        parameters=(P_r, P_rho, P_D, P_Q),
        constraints=(Constraint(r >= rho, "the profile lives in the rim: r >= rho"),),
        checks=(
            _check(
                "scipy solve_bvp with u = u' = 0 at a free necrotic radius (an unknown parameter), "
                "u(b) = Ub; the closed form evaluated at the ρ found",
                _run_necrotic_profile,
                _CORE_SPACE,
            ),
        ),
    )


def _run_necrotic_radius(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    radius = p["b_over_bcr"] * _scale(p)
    profile = _bvp_sphere(radius, p["D"], p["Q"], p["U_b"], necrotic=True)
    return d.twin(b=radius, D=p["D"], Q=p["Q"], U_b=p["U_b"]), profile.necrotic  # type: ignore[attr-defined]


def _cubic_root_holds(result: sp.Basic, printed: sp.Basic) -> bool:
    from ._derivation import zero_test

    # six 30-digit spot checks (the nested acos/cos is slow to evaluate), b above b_cr <= √27 ≈ 5.2
    status, _ = zero_test(
        printed.lhs.subs(rho, result.rhs) - printed.rhs,
        {b: (6.0, 9.0), D: (0.5, 1.5), Q: (0.5, 1.5), U_b: (0.5, 1.5)},
        draws=6,
    )
    return status != "failed"


@chapter.register("1.16d")
def necrotic_radius() -> Derivation:
    """Necrotic radius ρ = b (1/2 + cos((π + arccos(1 − 2 b_cr²/b²))/3)), the root of a cubic (1.16d)."""
    cubic = sp.Eq((b - rho) ** 2 * (b + 2 * rho), b_cr**2 * b)
    return Derivation(
        label="1.16d",
        title="Spherical tumour: the radius of the necrotic core",
        section="1.2.3",
        assumptions=("The profile (1.16c) with u(b) = Ub; b > b_cr.",),
        steps=(
            Step(_eq(sp.Subs(_NECROTIC, r, b), U_b), "the bath at the surface: u(b) = Ub", premise=True),
            Step(
                _eq((b - rho) ** 2 * (b + 2 * rho), b_cr**2 * b),
                "so (b − ρ)² (b + 2ρ) = (6 D Ub/Q) b = b_cr² b",
                using=((b_cr, _B_CR), (U_b, _NECROTIC.subs(r, b))),
            ),
            Step(
                _eq((b - b * _xi) ** 2 * (b + 2 * b * _xi) / b**3, 2 * _xi**3 - 3 * _xi**2 + 1),
                "with ξ = ρ/b the cubic is 2ξ³ − 3ξ² + 1 = β, β = (b_cr/b)²",
            ),
            Step(
                _eq(_xi, _ROOT),
                "the trigonometric root in (0, 1) (the others lie in (1, 3/2) and (−1/2, 0))",
                solves=sp.Eq(2 * _xi**3 - 3 * _xi**2 + 1, _beta),
                spot={_beta: (0.01, 0.99)},
            ),
            Step(_eq(_ROOT.subs(_beta, 1), 0), "ρ = 0 at b = b_cr: the core appears continuously"),
        ),
        result=sp.Eq(rho, _RHO),
        printed=sp.Eq(cubic.lhs.subs(b_cr, _B_CR), cubic.rhs.subs(b_cr, _B_CR)),
        verdict="agrees",
        agreement=_cubic_root_holds,
        note="The chapter gives no formula for the core; its condition u(b − a) = 0 leaves a free (see "
        "1.16c). With zero flux at the core the radius is the root above of the cubic (printed form "
        "here: the cubic itself, which the root satisfies). The rim a = b − ρ falls from b_cr at "
        "b = b_cr to √(2 D Ub/Q) as b → ∞ (1.16e).",
        parameters=(P_b, P_D, P_Q, P_Ub),
        constraints=(Constraint(b > _B_CR, "a necrotic core exists only for b > b_cr = sqrt(6 D Ub/Q)"),),
        checks=(
            _check(
                "scipy solve_bvp with u = u' = 0 at a free necrotic radius (an unknown parameter), u(b) = Ub",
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
    """The living rim a = b − ρ tends to √(2 D Ub/Q), the 1D permeation length, as b → ∞ (1.16e)."""
    rim = sp.Symbol("a_b", positive=True)
    _slope = sp.Symbol("a_prime", real=True)  # da/db
    return Derivation(
        label="1.16e",
        title="Spherical tumour: the rim thickness, from b_cr down to the 1D permeation length",
        section="1.2.3",
        assumptions=("(1.16d); a = b − ρ is the chapter's penetration length.",),
        steps=(
            Step(
                _eq(((b - rho) ** 2 * (b + 2 * rho)).subs(rho, b - rim), rim**2 * (3 * b - 2 * rim)),
                "with ρ = b − a the cubic reads a² (3b − 2a) = b_cr² b",
            ),
            Step(
                _eq(rim, b_cr),
                "at b = b_cr (ρ = 0) the rim is the whole ball",
                solves=sp.Eq(rim**2 * (3 * rim - 2 * rim), b_cr**2 * rim),
            ),
            Step(
                _eq(rim, b_cr / sp.sqrt(3)),
                "as b → ∞ at bounded a: a² (3 − 2a/b) = b_cr² tends to 3a² = b_cr²",
                solves=sp.Eq(sp.Limit(rim**2 * (3 - 2 * rim / b), b, sp.oo), b_cr**2),
            ),
            Step(_eq((b_cr / sp.sqrt(3)).subs(b_cr, _B_CR), _RIM_LIMIT), "b_cr/√3 = √(2 D Ub/Q)"),
            Step(
                _eq(_slope, (b_cr**2 - 3 * rim**2) / (6 * rim * (b - rim))),
                "differentiate the cubic in b: da/db, negative since a² = b_cr² b/(3b − 2a) > b_cr²/3",
                solves=sp.Eq(2 * rim * _slope * (3 * b - 2 * rim) + rim**2 * (3 - 2 * _slope), b_cr**2),
            ),
        ),
        result=sp.Eq(sp.Limit(b - rho, b, sp.oo), _RIM_LIMIT),
        printed=sp.Eq(sp.Limit(b - rho, b, sp.oo), _RIM_LIMIT),
        verdict="agrees",
        note="Not in the chapter, which treats a as a constant 'penetration length'. The rim falls "
        "monotonically from b_cr at b = b_cr to the 1D permeation length √(2DUb/Q) = b_cr/√3: for a "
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
    return closed[0], _sphere_simulation(p, times)


@chapter.register("1.16f")
def sphere_growth_law() -> Derivation:
    """Growth law of the sphere, ḃ = k ∫_0^b u dr, in closed form on both sides of b_cr (1.16f)."""
    return Derivation(
        label="1.16f",
        title="Spherical tumour: the growth law for b(t)",
        section="1.2.3",
        assumptions=(
            "(1.15): ∂t r(R0) = ∫_0^R0 ∂t γ dR0' = k ∫_0^R0 γ u dR0' = k ∫_0^r u dr'; at the surface, "
            "ḃ = k ∫_0^b u dr.",
            "u from (1.16a) for b <= b_cr and from (1.16c), (1.16d) for b > b_cr.",
        ),
        steps=(
            Step(
                _eq(b_dot, k * sp.Integral(u_of(r), (r, 0, b))),
                "integrate ∂t γ = k γ u over the material below the surface, with dr = γ dR0",
                premise=True,
            ),
            Step(
                _eq(k * sp.Integral(_SMALL, (r, 0, b)), _RATE_SMALL.subs(_B_CR, sp.sqrt(6 * D * U_b / Q))),
                "b <= b_cr: integrate (1.16a)",
            ),
            Step(
                _eq(k * sp.Integral(sp.expand(_NECROTIC), (r, rho, b)), _RATE_CORE),
                "b > b_cr: integrate (1.16c) over the rim [ρ, b]",
            ),
            Step(
                _eq(_RATE_SMALL.subs(b, _B_CR), k * Q * _B_CR**3 / (18 * D)),
                "at b = b_cr both branches give k Q b_cr³/(18D) = k Ub b_cr/3 (ρ = 0): ḃ is continuous",
            ),
        ),
        result=sp.Eq(b_dot, _RATE),
        printed=sp.Eq(b_dot, _RATE),
        verdict="agrees",
        note="Not in the chapter, which describes b(t) in words only; derived here from (1.15) as the "
        "chapter states it (radial growth, ∂r/∂R0 = γ). For b <= b_cr it has the form of the 1D law "
        "(1.11) with a → b_cr. Round-off in the b > b_cr branch grows like (b/a)³ × 1e-16 (about 1e-11 "
        "at b = 20 b_cr); beyond b ≈ 1000 b_cr use the limiting speed (1.16h).",
        parameters=(P_b, P_k, P_D, P_Q, P_Ub),
        checks=(
            _check(
                "Lagrangian simulation of (1.15) on 32 material cells, u from the numeric radial BVP "
                "(Chebyshev) at every instant, against solve_ivp of ḃ = (the closed form)",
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
    """A small sphere grows exponentially, b ≈ b(0) e^{k Ub t}, while b ≪ b_cr (1.16g)."""
    return Derivation(
        label="1.16g",
        title="Spherical tumour: exponential growth while b ≪ b_cr",
        section="1.2.3",
        assumptions=("(1.16f) for b <= b_cr; b(0) = R0.",),
        steps=(
            Step(
                _eq(sp.Limit(_RATE_SMALL / b, b, 0), k * U_b),
                "the specific rate ḃ/b tends to k Ub as b/b_cr → 0",
            ),
            Step(
                sp.Eq(b_of(t), R0 * sp.exp(k * U_b * t)),
                "integrate ḃ = k Ub b from b(0) = R0",
                ode=(sp.Eq(sp.Derivative(b_of(t), t), k * U_b * b_of(t)), {b_of(0): R0}),
            ),
            Step(
                _eq(_RATE_SMALL.subs(b, _B_CR) / _B_CR, k * U_b / 3),
                "at b = b_cr the specific rate is only k Ub/3",
            ),
        ),
        result=sp.Eq(b, R0 * sp.exp(k * U_b * t)),
        printed=sp.Eq(b, R0 * sp.exp(k * U_b * t)),
        verdict="agrees",
        note="The chapter: 'for b < b_c ... the entire sphere grows and so growth is exponential'. True "
        "in the limit b ≪ b_cr only: the specific rate ḃ/b falls short of k Ub by (2/3)(b/b_cr)². "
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
    """A large sphere grows linearly, ḃ → k Ub √(2 D Ub/Q)/3 as b → ∞ (1.16h)."""
    rim = sp.Symbol("a_b", positive=True)
    speed = k * U_b * _RIM_LIMIT / 3
    return Derivation(
        label="1.16h",
        title="Spherical tumour: the limiting linear speed",
        section="1.2.3",
        assumptions=("(1.16f) for b > b_cr with the rim a = b − ρ (1.16e).",),
        steps=(
            Step(
                _eq(sp.Limit(_RATE_CORE.subs(rho, b - rim), b, sp.oo), k * Q * rim**3 / (6 * D)),
                "as b → ∞ at bounded rim a the rate tends to k Q a³/(6D): a thin shell",
            ),
            Step(
                _eq((k * Q * rim**3 / (6 * D)).subs(rim, _RIM_LIMIT), speed),
                "with the limiting rim a = √(2 D Ub/Q) (1.16e)",
            ),
        ),
        result=sp.Eq(sp.Limit(b_dot, b, sp.oo), speed),
        printed=sp.Eq(sp.Limit(b_dot, b, sp.oo), speed),
        verdict="agrees",
        note="The chapter: 'growth is restricted to a spherical shell and so is equivalent to the tip "
        "growth problem ... transitions to a linear rate'. True as b → ∞, with the limiting speed above "
        "(the 1D Phase 2 speed (1.13) with κ u0 → k Ub). Unlike the 1D Phase 2, growth for b > b_cr is "
        "not exactly linear: ḃ falls from k Ub b_cr/3 at b = b_cr to this limit, √3 times smaller, so the "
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


# ===================================================================== §1.2.5 the layered tumour
P_n = Parameter(n, -_INF, _INF, meaning="dimensionless stress n = sigma/|sigma*| (any real)")
P_L = Parameter(L, 0, _INF, meaning="grown reference length of the tumour L > 0")
P_Ln = Parameter(L_n, 0, _INF, lower_open=False, meaning="reference length of the necrotic core L_n >= 0")
P_Lh = Parameter(L_h, 0, _INF, meaning="reference length of the healthy layer L_h > 0")
P_d = Parameter(d_wall, 0, _INF, meaning="distance to the wall d > 0")
P_at = Parameter(alpha_t, 0, _INF, meaning="stretch of the tumorous tissue alpha_t > 0")
P_an = Parameter(alpha_n, 0, _INF, meaning="stretch of the necrotic tissue alpha_n > 0")
P_ah = Parameter(alpha_h, 0, _INF, meaning="stretch of the healthy tissue alpha_h > 0")
P_ahs = Parameter(
    alpha_h_star, 0, _INF, meaning="healthy stretch at the homeostatic stress alpha_h(sigma*) > 0"
)

_MAGNITUDE = sp.Symbol("|sigma*|", positive=True)  # |σ*|, with σ* = −|σ*| < 0
_STOP = (1 + n) * sp.Heaviside(1 + n)
_L_of = sp.Function("L", positive=True)
_DIMLESS_SPACE = {"u0": (0.1, 3.0), "kappa": (0.1, 3.0), "magnitude": (0.1, 10.0)}


def _run_dimensionless_law(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stresses = np.linspace(-0.95, p["n_max"], 6)
    star = -p["magnitude"]  # σ* < 0
    sigma_ = stresses * p["magnitude"]
    alpha_, gamma_, u_star = 0.8, 1.7, 0.6
    ratio = 1 - sigma_ / star
    dimensional = p["kappa"] * alpha_ * gamma_ * (u_star * p["u0"]) * ratio * np.heaviside(ratio, 0.5)
    return d.twin(alpha=alpha_, gamma=gamma_, u=u_star, n=stresses), dimensional / (p["kappa"] * p["u0"])


@chapter.register("1.22")
def stress_growth_law() -> Derivation:
    """Growth law with a homeostatic stop, ∂t γ = κ α γ u (1 − σ/σ*) H(1 − σ/σ*) (1.22)."""
    ratio = 1 - sigma / sigma_star
    law = sp.Eq(gamma_dot, kappa * alpha * gamma * u * ratio * sp.Heaviside(ratio))
    return Derivation(
        label="1.22",
        title="Layered tumour: growth stopped at the homeostatic stress",
        section="1.2.5",
        assumptions=(
            "1D, no distributed load: the stress σ is uniform along necrotic, tumorous and healthy layers.",
            "Each tissue has a monotone constitutive law, inverted as α_n(σ), α_t(σ), α_h(σ).",
            "The healthy layer is held by a fixed wall at distance d from the tumour's centre.",
        ),
        steps=(Step(law, "(1.7) modified: growth slows as σ nears σ* and stops beyond it", premise=True),),
        result=law,
        printed=law,
        verdict="definition",
    )


@chapter.register("1.23")
def layered_scalings() -> Derivation:
    """Dimensionless variables: t = t*/(κ u0), lengths in a, σ = n |σ*|, u = u0 u* (1.23)."""
    relation = sp.Eq(sigma, n * _MAGNITUDE)
    return Derivation(
        label="1.23",
        title="Layered tumour: the dimensionless variables",
        section="1.2.5",
        assumptions=(
            "t = t*/(κ u0); l = a l*, L = a L*, L0 = a L0*, ℓ = a ℓ*; σ = n |σ*|; u = u0 u*.",
            "The stars are dropped afterwards.",
        ),
        steps=(Step(relation, "the stress scale is the homeostatic stress", premise=True),),
        result=relation,
        printed=relation,
        verdict="definition",
        note="The extraction garbles the list (1.23); read from the text and from (1.24)–(1.31).",
    )


@chapter.register("1.24")
def dimensionless_growth_law() -> Derivation:
    """Dimensionless growth law ∂t γ = α γ u (1 + n) H(1 + n), for σ* < 0 (1.24)."""
    ratio = 1 - sigma / sigma_star
    return Derivation(
        label="1.24",
        title="Layered tumour: the dimensionless growth law",
        section="1.2.5",
        assumptions=("(1.22) in the variables (1.23), with a compressive homeostatic stress σ* < 0.",),
        steps=(
            Step(
                _eq(ratio.subs({sigma: n * _MAGNITUDE, sigma_star: -_MAGNITUDE}), 1 + n),
                "σ* = −|σ*| < 0: 1 − σ/σ* = 1 + n",
            ),
            Step(
                _eq(kappa * alpha * gamma * (u0 * u) * _STOP / (kappa * u0), alpha * gamma * u * _STOP),
                "time in units of 1/(κ u0), u in units of u0",
            ),
        ),
        result=sp.Eq(gamma_dot, alpha * gamma * u * _STOP),
        printed=sp.Eq(gamma_dot, alpha * gamma * u * _STOP),
        verdict="agrees",
        note="Holds for σ* < 0 only (the case of Fig 1.5); for σ* > 0 the factor is (1 − n) H(1 − n).",
        parameters=(P_alpha, P_gamma, P_u, P_n),
        checks=(
            _check(
                "(1.22) evaluated in dimensional variables (σ* < 0) and rescaled by (1.23)",
                _run_dimensionless_law,
                {**_DIMLESS_SPACE, "n_max": (0.0, 3.0)},
            ),
        ),
    )


def _unit_state(length: float, phase: int | None = None) -> _nutrient.NutrientState:
    """The numeric nutrient in the units of (1.23): a = 1, u0 = 1 (D = 1, Q = 2)."""
    return _nutrient.line_nutrient(length, 1.0, 2.0, 1.0, phase)


def _run_unit_profile1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    where = np.linspace(0.0, 1.4 * p["l"], 12)
    state = _unit_state(p["l"], phase=1)
    return d.twin(x=where, l=p["l"]), np.where(where > p["l"], 1.0, state(np.minimum(where, p["l"])))


@chapter.register("1.25")
def dimensionless_profile1() -> Derivation:
    """Dimensionless Phase 1 profile u = x² + 1 − l² for x ≤ l (1.25)."""
    profile = x**2 + 1 - l**2
    return Derivation(
        label="1.25",
        title="Layered tumour, Phase 1: the dimensionless nutrient profile",
        section="1.2.5",
        assumptions=("(1.9) in the variables (1.23).",),
        steps=(
            Step(
                _eq(_PHASE1.subs({s: a * x, l: a * l}, simultaneous=True) / u0, profile),
                "s = a x, l = a l*, u = u0 u*",
            ),
        ),
        result=sp.Eq(u, sp.Piecewise((1, x > l), (profile, True))),
        printed=sp.Eq(u, sp.Piecewise((1, x > l), (profile, True))),
        verdict="agrees",
        parameters=(P_x, P_l),
        constraints=(Constraint(l <= 1, "the Phase 1 profile holds only for l <= 1"),),
        checks=(
            _check(
                "numeric BVP u'' = 2, u'(0) = 0, u(l) = 1 (Chebyshev collocation)",
                _run_unit_profile1,
                {"l": (0.05, 1.0)},
            ),
        ),
    )


def _wall_position(stretches: list[float], lengths: list[float]) -> float:
    """Current position of the wall: solve_ivp of ds/dS = α(S) through the layers, layer by layer."""
    position = 0.0
    for stretch, length in zip(stretches, lengths, strict=True):
        position = float(_solve_ivp(lambda _, y, c=stretch: [c], (0.0, length), [position]).y[0, -1])
    return position


def _run_wall1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    closed = d.twin(L=p["L"], L_h=p["L_h"], alpha_t=p["alpha_t"], alpha_h=p["alpha_h"])
    return closed, _wall_position([p["alpha_t"], p["alpha_h"]], [p["L"], p["L_h"]])


_LAYER_SPACE = {"L_h": (0.1, 5.0), "alpha_h": (0.2, 2.0)}


@chapter.register("1.26")
def wall_constraint_phase1() -> Derivation:
    """Phase 1 wall constraint d = L α_t(n) + L_h α_h(n), an implicit equation for n (1.26)."""
    return Derivation(
        label="1.26",
        title="Layered tumour, Phase 1: the wall constraint",
        section="1.2.5",
        assumptions=(
            "The stress is uniform, so each layer has a uniform stretch α_t(n) or α_h(n).",
            "The tumour's grown reference length is L, the healthy layer's L_h (= d − L0 when the "
            "tumour starts stress-free at L0).",
        ),
        steps=(
            Step(
                _eq(
                    sp.Integral(alpha_t, (S, 0, L)) + sp.Integral(alpha_h, (S, 0, L_h)),
                    L * alpha_t + L_h * alpha_h,
                ),
                "the current lengths of the two layers add up to d",
            ),
        ),
        result=sp.Eq(d_wall, L * alpha_t + L_h * alpha_h),
        printed=sp.Eq(d_wall, L * alpha_t + L_h * alpha_h),
        verdict="agrees",
        note="The printed middle step integrates the healthy layer over [0, d − L0]: its reference "
        "length when the tumour starts stress-free at L0, named L_h in the last step.",
        parameters=(P_L, P_Lh, P_at, P_ah),
        checks=(
            _check(
                "solve_ivp of ds/dS = α through the two layers",
                _run_wall1,
                {**_LAYER_SPACE, "L": (0.1, 5.0), "alpha_t": (0.2, 2.0)},
            ),
        ),
    )


_GROWTH1 = _STOP * alpha_t * L * (1 - sp.Rational(2, 3) * alpha_t**2 * L**2)


def _run_growth1(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stresses = np.linspace(-1.5, p["n_max"], 7)
    front = p["front"]
    intake = _unit_state(front, phase=1).intake
    reference = np.where(stresses > -1, (1 + stresses) * intake, 0.0)
    lengths = front / p["alpha_t"]
    return d.twin(n=stresses, alpha_t=p["alpha_t"], L=lengths), reference


@chapter.register("1.27")
def phase1_tumour_growth() -> Derivation:
    """Phase 1 growth ∂t L = H(1 + n)(1 + n) α_t L (1 − (2/3) α_t² L²) (1.27)."""
    front = alpha_t * L
    return Derivation(
        label="1.27",
        title="Layered tumour, Phase 1: growth of the tumour",
        section="1.2.5",
        assumptions=("(1.24) integrated over the tumour's material; the profile (1.25) with l = α_t L.",),
        steps=(
            Step(
                _eq(sp.Derivative(_L_of(t), t), _STOP * sp.Integral(u_of(s), (s, 0, l))),
                "∂t L = ∫ ∂t γ dS0 = H(1+n)(1+n) ∫ α γ u dS0 = H(1+n)(1+n) ∫_0^l u ds",
                premise=True,
            ),
            Step(
                _eq(
                    sp.Integral(s**2 + 1 - front**2, (s, 0, front)),
                    front * (1 - sp.Rational(2, 3) * front**2),
                ),
                "integrate (1.25) up to the front l = α_t L",
            ),
        ),
        result=sp.Eq(sp.Derivative(_L_of(t), t), _GROWTH1),
        printed=sp.Eq(sp.Derivative(_L_of(t), t), _GROWTH1),
        verdict="agrees",
        parameters=(P_n, P_at, P_L),
        constraints=(
            Constraint(alpha_t * L <= 1 + _SLACK, "Phase 1 holds only while the front alpha_t L <= 1"),
        ),
        checks=(
            _check(
                "(1 + n) ∫_0^l u with u from the numeric BVP u'' = 2 (Chebyshev collocation)",
                _run_growth1,
                {"front": (0.05, 1.0), "alpha_t": (0.2, 2.0), "n_max": (0.0, 2.0)},
            ),
        ),
    )


def _run_unit_profile2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    where = np.linspace(0.0, 1.3 * p["l"], 14)
    state = _unit_state(p["l"], phase=2)
    return d.twin(x=where, l=p["l"]), np.where(where > p["l"], 1.0, state(np.minimum(where, p["l"])))


@chapter.register("1.28")
def dimensionless_profile2() -> Derivation:
    """Dimensionless Phase 2 profile u = (x + 1 − l)² on [l − 1, l], 0 below (1.28)."""
    profile = (x + 1 - l) ** 2
    return Derivation(
        label="1.28",
        title="Layered tumour, Phase 2: the dimensionless nutrient profile",
        section="1.2.5",
        assumptions=("(1.12) in the variables (1.23).",),
        steps=(
            Step(
                _eq(_PHASE2.subs({x: a * x, l: a * l}, simultaneous=True) / u0, profile),
                "x = a x*, l = a l*, u = u0 u*",
            ),
        ),
        result=sp.Eq(u, sp.Piecewise((1, x > l), (profile, x >= l - 1), (0, True))),
        printed=sp.Eq(u, sp.Piecewise((1, x > l), (profile, x >= l - 1), (0, True))),
        verdict="agrees",
        parameters=(P_x, P_l),
        constraints=(Constraint(l >= 1, "the Phase 2 profile holds only for l >= 1"),),
        checks=(
            _check(
                "numeric free-boundary BVP u'' = 2, u = u' = 0 at the necrotic boundary, u(l) = 1",
                _run_unit_profile2,
                {"l": (1.05, 6.0)},
            ),
        ),
    )


_GROWTH2 = _STOP / 3


def _run_growth2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stresses = np.linspace(-1.5, p["n_max"], 7)
    intake = _unit_state(p["front"], phase=2).intake
    return d.twin(n=stresses), np.where(stresses > -1, (1 + stresses) * intake, 0.0)


@chapter.register("1.29")
def phase2_tumour_growth() -> Derivation:
    """Phase 2 growth ∂t(L_n + L_t) = H(1 + n)(1 + n)/3 (1.29)."""
    core = alpha_n * L_n
    total = sp.Derivative(_L_of(t), t)
    return Derivation(
        label="1.29",
        title="Layered tumour, Phase 2: growth of necrotic plus tumorous tissue",
        section="1.2.5",
        assumptions=("As (1.27), with the Phase 2 profile (1.28); the core ends at α_n L_n = l − 1.",),
        steps=(
            Step(
                _eq(sp.Integral((s - core) ** 2, (s, core, core + 1)), sp.Rational(1, 3)),
                "only the rim [α_n L_n, α_n L_n + 1] takes up nutrient",
            ),
        ),
        result=sp.Eq(total, _GROWTH2),
        printed=sp.Eq(total, _GROWTH2),
        verdict="agrees",
        note="L here is the total grown length L_n + L_t of necrotic and tumorous tissue. The chapter "
        "writes ∂t(L_n + L), its L being the tumorous length, named L_t in (1.31): notation, not "
        "mathematics.",
        parameters=(P_n,),
        checks=(
            _check(
                "(1 + n) ∫_0^l u with u from the numeric free-boundary BVP u'' = 2",
                _run_growth2,
                {"front": (1.05, 6.0), "n_max": (0.0, 2.0)},
            ),
        ),
    )


def _run_wall2(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    front = p["front"]
    rim = front - _unit_state(front, phase=2).necrotic  # the living rim's current width
    core = (front - rim) / p["alpha_n"]
    closed = d.twin(L_n=core, alpha_n=p["alpha_n"], alpha_h=p["alpha_h"], L_h=p["L_h"])
    reference = _wall_position(
        [p["alpha_n"], p["alpha_t"], p["alpha_h"]], [core, rim / p["alpha_t"], p["L_h"]]
    )
    return closed, reference


@chapter.register("1.30")
def wall_constraint_phase2() -> Derivation:
    """Phase 2 wall constraint d = L_n α_n + 1 + α_h L_h (1.30)."""
    return Derivation(
        label="1.30",
        title="Layered tumour, Phase 2: the wall constraint",
        section="1.2.5",
        assumptions=("Three layers: necrotic L_n, tumorous L_t, healthy L_h; α_t L_t = 1 (1.31).",),
        steps=(
            Step(
                _eq(L_n * alpha_n + L_t * alpha_t + L_h * alpha_h, L_n * alpha_n + 1 + alpha_h * L_h),
                "the tumorous rim has current length 1",
                using=((L_t, 1 / alpha_t),),
            ),
        ),
        result=sp.Eq(d_wall, L_n * alpha_n + 1 + alpha_h * L_h),
        printed=sp.Eq(d_wall, L_n * alpha_n + 1 + alpha_h * L_h),
        verdict="agrees",
        parameters=(P_Ln, P_an, P_ah, P_Lh),
        checks=(
            _check(
                "solve_ivp of ds/dS = α through the three layers, the rim width from the numeric "
                "free-boundary BVP",
                _run_wall2,
                {**_LAYER_SPACE, "front": (1.05, 6.0), "alpha_n": (0.2, 2.0), "alpha_t": (0.2, 2.0)},
            ),
        ),
    )


def _run_rim(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    fronts = np.linspace(1.05, p["front"], 4)
    widths = [x_ - _unit_state(x_, phase=2).necrotic for x_ in fronts]
    return np.full(fronts.size, d.twin()), widths


@chapter.register("1.31")
def rim_current_length() -> Derivation:
    """The tumorous tissue spans a current length α_t L_t = 1, the permeation length (1.31)."""
    return Derivation(
        label="1.31",
        title="Layered tumour, Phase 2: the tumorous rim has current length 1",
        section="1.2.5",
        assumptions=("Tissue is tumorous where it receives nutrient, necrotic where u = 0 (1.28).",),
        steps=(
            Step(_eq(sp.Subs((x + 1 - l) ** 2, x, l - 1), 0), "(1.28) vanishes at x = l − 1"),
            Step(_eq(l - (l - 1), 1), "the rim [l − 1, l] has length 1 in units of a"),
        ),
        result=sp.Eq(alpha_t * L_t, 1),
        printed=sp.Eq(alpha_t * L_t, 1),
        verdict="agrees",
        parameters=(),
        checks=(
            _check(
                "the rim width l − ρ from the numeric free-boundary BVP u'' = 2 (brentq on the flux)",
                _run_rim,
                {"front": (1.1, 8.0)},
            ),
        ),
    )


# ----------------------------------------------------------------------- the layered solver
Material = Callable[[float], float]


def neo_hookean_material(modulus_ratio: float = 1.0) -> Material:
    """α(n) of the Fig 1.5 neo-Hookean tissue σ = µ/3 (α² − 1/α), µ = modulus_ratio |σ*| (Fig 1.5).

    Parameters
    ----------
    modulus_ratio : float
        µ/|σ*| > 0; Fig 1.5 takes µ_n = µ_t = µ_h = −σ*, i.e. 1.

    Returns
    -------
    callable
        n ↦ α with n = σ/|σ*|, the real positive root of the cubic (1.2b) with modulus µ/3.
    """
    ratio = Parameter(sp.Symbol("modulus_ratio", positive=True), 0, _INF, meaning="mu/|sigma*| > 0")
    value = float(ratio.validate(modulus_ratio))
    root = _scalar_root()

    def stretch(stress: float) -> float:
        return root(stress, value / 3.0)

    return stretch


@cache
def _scalar_root() -> Callable[[float, float], float]:
    # the closed-form root (1.2b) for scalars: lambdified with ``math``, a Piecewise evaluates one
    # branch only, some 100 times faster than the array twin inside a root finder
    record = chapter["1.2b"]
    return sp.lambdify([sigma, mu], record.result.rhs, "math")


_FIG_1_5 = {"d": 3.0, "Lh": 2.5, "t_end": 100.0}


def _default_materials() -> dict[str, Material]:
    return {"n": neo_hookean_material(), "t": neo_hookean_material(), "h": neo_hookean_material()}


def _check_materials(materials: Mapping[str, Material], top: float) -> None:
    if set(materials) != {"n", "t", "h"}:
        raise ValueError(
            "parameter 'materials' must map 'n', 't', 'h' to stretch functions alpha(n); "
            f"got {sorted(materials)}"
        )
    grid = np.linspace(-1.0, top, 121)
    for name, material in materials.items():
        if not callable(material):
            raise ValueError(f"material {name!r} must be callable n -> alpha; got {material!r}")
        values = np.array([float(material(float(g))) for g in grid])
        if not np.all(np.isfinite(values)) or np.any(values <= 0):
            raise ValueError(f"material {name!r} must give a finite stretch alpha > 0 for n in [-1, {top:g}]")
        steps = np.diff(values)
        if np.any(steps <= 0):
            where = int(np.argmax(steps <= 0))
            raise ValueError(
                f"material {name!r} is not monotone: alpha(n) does not increase between "
                f"n = {grid[where]:.4g} and n = {grid[where + 1]:.4g} (the chapter needs a monotone law)"
            )


def _stress_root(constraint: Callable[[float], float], start: float = 0.0) -> float:
    """The n at which the increasing ``constraint(n)`` vanishes: bracketed brentq."""
    low, high = min(start, -1.0) - 1e-9, max(start, 0.0) + 1e-9
    for _ in range(200):
        if constraint(low) <= 0:
            break
        low = -1.0 + 2.0 * (low + 1.0) if low < -1.0 else low - 1.0
    for _ in range(200):
        if constraint(high) >= 0:
            break
        high = 2.0 * high + 1.0
    if not constraint(low) <= 0 <= constraint(high):
        raise ValueError("no stress satisfies the wall constraint for these lengths and materials")
    return _nutrient._root(constraint, low, high)


class LayeredTumour:
    """The solution of the closed systems (1.26)–(1.27) and (1.29)–(1.31), in the variables (1.23).

    Attributes
    ----------
    d, Lh, L0, t_end
        The wall, the healthy layer's reference length, the tumour's initial grown length, the span.
    t_switch
        When the front reaches l = 1 (Phase 1 → 2); ``math.inf`` if not within ``t_end``.
    l_inf
        The asymptote (1.32) of the front, d − α_h(−1) L_h.
    n0
        The initial stress.
    """

    def __init__(
        self, d: float, Lh: float, L0: float, t_end: float, materials: Mapping[str, Material]
    ) -> None:
        self.d, self.Lh, self.L0, self.t_end = d, Lh, L0, t_end
        self.materials = dict(materials)
        _check_materials(self.materials, 1.0)
        alpha_n_, alpha_t_, alpha_h_ = (self.materials[key] for key in ("n", "t", "h"))
        self._alpha = (alpha_n_, alpha_t_, alpha_h_)
        self.n0 = _stress_root(lambda m: L0 * alpha_t_(m) + Lh * alpha_h_(m) - d)
        if self.n0 <= -1.0:
            raise ValueError(
                f"the layers start at or beyond the homeostatic stress (n0 = {self.n0:.6g} <= -1), so "
                "nothing grows: parameter 'd' must exceed L0 alpha_t(-1) + Lh alpha_h(-1) = "
                f"{L0 * alpha_t_(-1.0) + Lh * alpha_h_(-1.0):.6g}"
            )
        if self.n0 > 0.0:
            _check_materials(self.materials, self.n0 + 1.0)
        if alpha_t_(self.n0) * L0 >= 1.0:
            raise ValueError(
                f"the tumour starts at or beyond the permeation length (l(0) = {alpha_t_(self.n0) * L0:.6g} "
                ">= 1, Phase 2): parameter 'L0' must give alpha_t(n0) L0 < 1"
            )
        self.l_inf = float(chapter["1.32"].twin(d=d, L_h=Lh, alpha_h_star=alpha_h_(-1.0)))
        self._solve()

    # -- the two phases --------------------------------------------------------------------------
    def _stress1(self, length: float) -> float:
        _, alpha_t_, alpha_h_ = self._alpha
        return _stress_root(lambda m: length * alpha_t_(m) + self.Lh * alpha_h_(m) - self.d, self.n0)

    def _stress2(self, total: float) -> float:
        alpha_n_, alpha_t_, alpha_h_ = self._alpha
        return _stress_root(
            lambda m: alpha_n_(m) * (total - 1.0 / alpha_t_(m)) + 1.0 + alpha_h_(m) * self.Lh - self.d,
            self.n0,
        )

    def _solve(self) -> None:
        growth1, growth2 = chapter["1.27"].twin, chapter["1.29"].twin
        alpha_t_ = self._alpha[1]

        def phase1(_: float, y: np.ndarray) -> list[float]:
            stress = self._stress1(float(y[0]))
            # (1.27) continued past l = 1 (its constraint ignored): the stages of the step in which
            # the event l = 1 falls may overshoot it, and must see the smooth Phase 1 law, no kink
            return [growth1.branch(0, n=stress, alpha_t=alpha_t_(stress), L=float(y[0]))]

        def reaches(_: float, y: np.ndarray) -> float:
            return alpha_t_(self._stress1(float(y[0]))) * float(y[0]) - 1.0

        reaches.terminal = True  # type: ignore[attr-defined]

        def phase2(_: float, y: np.ndarray) -> list[float]:
            return [growth2(n=self._stress2(float(y[0])))]

        first = _solve_ivp(
            phase1, (0.0, self.t_end), [self.L0], events=reaches, dense_output=True, rtol=1e-11
        )
        self._first = first.sol
        if first.t_events[0].size:
            self.t_switch = float(first.t_events[0][0])
            start = float(first.y_events[0][0][0])
            second = _solve_ivp(
                phase2,
                (self.t_switch, max(self.t_end, self.t_switch)),
                [start],
                dense_output=True,
                rtol=1e-11,
            )
            self._second = second.sol
        else:
            self.t_switch = math.inf
            self._second = None

    def _times(self, t: ArrayLike) -> np.ndarray:
        return Parameter(
            sp.Symbol("t"),
            0,
            self.t_end,
            lower_open=False,
            upper_open=False,
            meaning=f"time in [0, t_end = {self.t_end:g}]",
        ).validate(t)

    def _state(self, time: float) -> tuple[int, float]:
        if time <= self.t_switch:
            return 1, float(self._first(time)[0])
        return 2, float(self._second(time)[0])

    def n(self, t: ArrayLike) -> Any:
        """The dimensionless stress n(t) = σ/|σ*| over both phases (Fig 1.5, left)."""
        times = self._times(t)
        out = np.array(
            [self._stress1(v) if p == 1 else self._stress2(v) for p, v in map(self._state, times.ravel())]
        )
        return float(out[0]) if times.ndim == 0 else out.reshape(times.shape)

    def l(self, t: ArrayLike) -> Any:  # noqa: E743 (the chapter's name)
        """The front l(t) in units of a over both phases (Fig 1.5, right)."""
        times = self._times(t)
        alpha_n_, alpha_t_, _ = self._alpha
        values = []
        for phase, value in map(self._state, times.ravel()):
            if phase == 1:
                values.append(alpha_t_(self._stress1(value)) * value)
            else:
                stress = self._stress2(value)
                values.append(alpha_n_(stress) * (value - 1.0 / alpha_t_(stress)) + 1.0)
        out = np.array(values)
        return float(out[0]) if times.ndim == 0 else out.reshape(times.shape)

    def __repr__(self) -> str:
        return (
            f"LayeredTumour(d={self.d!r}, Lh={self.Lh!r}, L0={self.L0!r}, t_end={self.t_end!r}, "
            f"t_switch={self.t_switch:.6g}, l_inf={self.l_inf:.6g})"
        )


def layered(
    d: float = _FIG_1_5["d"],
    Lh: float = _FIG_1_5["Lh"],
    L0: float | None = None,
    t_end: float = _FIG_1_5["t_end"],
    materials: Mapping[str, Material] | None = None,
) -> LayeredTumour:
    """The stress-coupled layered tumour of Fig 1.5, (1.26)–(1.31), in the variables (1.23) (1.32).

    Parameters
    ----------
    d : float
        Distance from the tumour's centre to the wall, in units of the permeation length a.
        Default 3 (the chapter gives no value).
    Lh : float
        Reference length of the healthy layer, default 2.5.
    L0 : float, optional
        Initial grown length of the tumour; default ``d - Lh``, a stress-free start (Fig 1.5).
    t_end : float
        End of the solution, in units of 1/(κ u0); default 100.
    materials : mapping, optional
        ``{"n": α_n, "t": α_t, "h": α_h}``, each a monotone increasing stretch α(n) of the
        dimensionless stress n = σ/|σ*|. Default: the Fig 1.5 neo-Hookean tissues
        σ = µ/3 (α² − 1/α) with µ = −σ* (:func:`neo_hookean_material`).

    Returns
    -------
    LayeredTumour
        With ``t_switch``, ``l_inf`` and the callables ``n(t)``, ``l(t)`` over both phases.

    Raises
    ------
    ValueError
        For non-positive or non-finite lengths, d not larger than the initial lengths, a start at
        or beyond the homeostatic stress, a start in Phase 2, or a material that is not monotone.
    """
    names = {"d": d, "Lh": Lh, "t_end": t_end}
    if L0 is not None:
        names["L0"] = L0
    for name, value in names.items():
        Parameter(
            sp.Symbol(name),
            0,
            _INF,
            lower_open=name != "t_end",
            meaning=f"{name} >= 0" if name == "t_end" else f"{name} > 0",
        ).validate(value)
    start = float(d) - float(Lh) if L0 is None else float(L0)
    if start <= 0:
        raise ValueError(
            f"parameter 'd' ({d!r}) must be larger than 'Lh' ({Lh!r}) for a stress-free start (L0 = d - Lh)"
        )
    if float(d) <= max(start, float(Lh)):
        raise ValueError(
            f"parameter 'd' ({d!r}) must be larger than the initial lengths L0 = {start!r} and Lh = {Lh!r}"
        )
    chosen = _default_materials() if materials is None else materials
    if not isinstance(chosen, Mapping):
        raise ValueError(
            f"parameter 'materials' must be a mapping {{'n', 't', 'h'}} -> alpha(n); got {chosen!r}"
        )
    return LayeredTumour(float(d), float(Lh), start, float(t_end), chosen)


# ------------------------------------------------------------ the dimensional model, for (1.32)
def _dimensional_model(p: Mapping[str, float], times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The layered tumour in dimensional variables, built from (1.22), the layer constraint and the
    numeric nutrient BVP: σ from the wall constraint with the dimensional neo-Hookean laws
    σ = µ_i/3 (α² − 1/α) inverted by brentq, growth ∂t(grown length) = κ (1 − σ/σ*) H ∫_0^l u,
    the phase switched by the event l = a. Returns σ/|σ*| and l/a at ``times``·1/(κ u0)."""
    from ._numeric import invert_increasing

    kappa_, u0_, a_, star = p["kappa"], p["u0"], p["a"], -p["magnitude"]
    D_ = 1.3
    Q_ = 2 * D_ * u0_ / a_**2
    moduli = {key: p[f"mu_{key}"] * p["magnitude"] for key in "nth"}
    wall, healthy = p["d"] * a_, p["Lh"] * a_
    # the living rim's width, measured on the numeric free-boundary problem of a long line
    rim = 10 * a_ - _nutrient.line_nutrient(10 * a_, D_, Q_, u0_, phase=2).necrotic

    def stretch(key: str, stress: float) -> float:
        return invert_increasing(lambda x_: moduli[key] / 3 * (x_**2 - 1 / x_), stress)

    def bracket(constraint: Callable[[float], float]) -> float:
        return _stress_root(lambda m: constraint(m * p["magnitude"]), 0.0) * p["magnitude"]

    def stress1(grown: float) -> float:
        return bracket(lambda sg: grown * stretch("t", sg) + healthy * stretch("h", sg) - wall)

    def stress2(grown: float) -> float:
        return bracket(
            lambda sg: (
                stretch("n", sg) * (grown - rim / stretch("t", sg)) + rim + stretch("h", sg) * healthy - wall
            )
        )

    def factor(stress: float) -> float:
        ratio = 1 - stress / star
        return ratio if ratio > 0 else 0.0

    def phase1(_: float, y: np.ndarray) -> list[float]:
        sg = stress1(float(y[0]))
        front = stretch("t", sg) * float(y[0])
        return [kappa_ * factor(sg) * _nutrient.line_nutrient(front, D_, Q_, u0_, phase=1).intake]

    def phase2(_: float, y: np.ndarray) -> list[float]:
        sg = stress2(float(y[0]))
        front = stretch("n", sg) * (float(y[0]) - rim / stretch("t", sg)) + rim
        return [kappa_ * factor(sg) * _nutrient.line_nutrient(front, D_, Q_, u0_, phase=2).intake]

    def reaches(_: float, y: np.ndarray) -> float:
        return stretch("t", stress1(float(y[0]))) * float(y[0]) - a_

    reaches.terminal = True  # type: ignore[attr-defined]
    scale = 1 / (kappa_ * u0_)
    span = float(times[-1]) * scale
    first = _solve_ivp(phase1, (0.0, span), [p["L0"] * a_], events=reaches, dense_output=True, rtol=1e-11)
    switch = float(first.t_events[0][0]) if first.t_events[0].size else math.inf
    second = None
    if math.isfinite(switch):
        second = _solve_ivp(
            phase2,
            (switch, max(span, switch)),
            [float(first.y_events[0][0][0])],
            dense_output=True,
            rtol=1e-11,
        )
    stresses, fronts = [], []
    for time in times * scale:
        if time <= switch:
            grown = float(first.sol(time)[0])
            sg = stress1(grown)
            fronts.append(stretch("t", sg) * grown)
        else:
            grown = float(second.sol(time)[0])
            sg = stress2(grown)
            fronts.append(stretch("n", sg) * (grown - rim / stretch("t", sg)) + rim)
        stresses.append(sg)
    return np.array(stresses) / p["magnitude"], np.array(fronts) / a_


def _run_asymptote(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    from ._numeric import invert_increasing

    sample = {**_DIMENSIONAL, **p, "d": p["L0"] + p["Lh"]}  # a stress-free start
    _, fronts = _dimensional_model(sample, np.array([0.0, p["T"]]))
    healthy = invert_increasing(lambda x_: sample["mu_h"] / 3 * (x_**2 - 1 / x_), -1.0)  # α_h at σ = σ*
    return d.twin(d=sample["d"], L_h=p["Lh"], alpha_h_star=healthy), fronts[-1]


#: the dimensional constants of the independent model (κ, u0, a, |σ*|) and the Fig 1.5 moduli µ_i/|σ*|
_DIMENSIONAL = {"kappa": 0.7, "u0": 1.4, "a": 0.8, "magnitude": 2.0, "mu_n": 1.0, "mu_t": 1.0, "mu_h": 1.0}


@chapter.register("1.32")
def layered_asymptote() -> Derivation:
    """Asymptote of the front, l → d − α_h(σ*) L_h as t → ∞ (1.32)."""
    return Derivation(
        label="1.32",
        title="Layered tumour: the asymptotic size",
        section="1.2.5",
        assumptions=(
            "(1.29)–(1.31); growth stops only where 1 + n = 0, so the stress tends to σ* (n → −1).",
        ),
        steps=(
            Step(_eq(sp.Subs(_GROWTH2, n, -1), 0), "(1.29) stops growing at n = −1 only"),
            Step(
                _eq(d_wall - alpha_h * L_h, L_n * alpha_n + 1),
                "(1.30) solved for the front l = α_n L_n + 1",
                using=((d_wall, L_n * alpha_n + 1 + alpha_h * L_h),),
            ),
            Step(sp.Eq(alpha_h, alpha_h_star), "at n = −1 the healthy stretch is α_h(σ*)", premise=True),
        ),
        result=sp.Eq(sp.Limit(l_of(t), t, sp.oo), d_wall - alpha_h_star * L_h),
        printed=sp.Eq(sp.Limit(l_of(t), t, sp.oo), d_wall - alpha_h_star * L_h),
        verdict="agrees",
        note="Fig 1.5 (µ_i = −σ*): α_h(σ*) is the root of α³ + 3α − 1 = 0, about 0.3222. The approach "
        "to the asymptote is exponential, not reached in finite time. The size is set by d, the "
        "healthy tissue's law and σ*, as the chapter concludes.",
        parameters=(P_d, P_Lh, P_ahs),
        checks=(
            _check(
                "the dimensional model from (1.22), the wall constraint (brentq on σ with the "
                "dimensional neo-Hookean laws) and the numeric nutrient BVP, integrated to t = T",
                _run_asymptote,
                {
                    "L0": (0.2, 0.9),
                    "Lh": (1.5, 3.0),
                    "mu_n": (0.5, 2.0),
                    "mu_t": (0.5, 2.0),
                    "mu_h": (0.5, 2.0),
                    "T": (1500.0, 2000.0),
                },
                extra=({"L0": 0.5, "Lh": 2.5, "mu_n": 1.0, "mu_t": 1.0, "mu_h": 1.0, "T": 1500.0},),
                draws=2,
            ),
        ),
    )


# ===================================================================== public functions
def _phase1_start(l0: ArrayLike, a: ArrayLike) -> None:
    start, length = P_l0.validate(l0), P_a.validate(a)
    bad = np.broadcast_to(start >= length, np.broadcast_shapes(start.shape, length.shape))
    if np.any(bad):
        first = np.unravel_index(np.argmax(bad), bad.shape) if bad.ndim else ()
        got_l0 = float(np.broadcast_to(start, bad.shape)[first])
        got_a = float(np.broadcast_to(length, bad.shape)[first])
        raise ValueError(
            f"parameter 'l0' must be less than 'a': Phase 1 starts below the permeation length "
            f"(for l0 >= a the front is linear from the start, (1.14)); got l0={got_l0!r}, a={got_a!r}"
        )


def front_1d(t: ArrayLike, l0: ArrayLike, a: ArrayLike, kappa_u0: ArrayLike) -> Any:
    """Front l(t) of the 1D tumour across both phases, from l(0) = l0 < a (1.14b).

    Parameters
    ----------
    t : float or array
        Time, t >= 0.
    l0 : float or array
        Initial front position, 0 < l0 < a.
    a : float or array
        Permeation length √(2 D u0/Q) > 0.
    kappa_u0 : float or array
        Growth rate κ u0 > 0 (the results depend on κ and u0 through their product only).

    Returns
    -------
    float or ndarray
        (1.11a) until t_cr (1.14a), then a + κ u0 a (t − t_cr)/3 (1.14).

    Raises
    ------
    ValueError
        For l0 >= a (no Phase 1), a non-positive or non-finite parameter, or t < 0.
    """
    _phase1_start(l0, a)
    return chapter["1.14b"].twin(t=t, l0=l0, a=a, kappa=kappa_u0, u0=1.0)


def crossover_time(l0: ArrayLike, a: ArrayLike, kappa_u0: ArrayLike) -> Any:
    """Crossover time t_cr = ln((3a² − 2 l0²)/l0²)/(2 κ u0), when the front reaches a (1.14a).

    Parameters
    ----------
    l0 : float or array
        Initial front position, 0 < l0 < a.
    a : float or array
        Permeation length > 0.
    kappa_u0 : float or array
        Growth rate κ u0 > 0.

    Returns
    -------
    float or ndarray
        t_cr >= 0.
    """
    _phase1_start(l0, a)
    return chapter["1.14a"].twin(l0=l0, a=a, kappa=kappa_u0, u0=1.0)


def sphere_critical_radius(D: ArrayLike, Q: ArrayLike, Ub: ArrayLike) -> Any:
    """Critical radius b_cr = √(6 D Ub/Q) of the spherical tumour, where u(0) = 0 (1.16b).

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
    return chapter["1.16b"].twin(D=D, Q=Q, U_b=Ub)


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
    return chapter["1.16d"].twin(b=b, D=D, Q=Q, U_b=Ub)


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
    return chapter["1.16f"].twin(b=b, k=k, D=D, Q=Q, U_b=Ub)


def timescale_study(
    ratios: tuple[float, ...] = (0.1, 0.03, 0.01, 0.003), l0: float = 0.5, cells: int = 80
) -> list[tuple[float, float]]:
    """Error of the full problem (1.8) with growth against the quasi-static front, per ratio ε (1.14b).

    Parameters
    ----------
    ratios : tuple of float
        ε = κ u0 a²/D, the diffusion time over the growth time; the quasi-static limit is ε → 0.
    l0 : float
        Initial front, in units of a (0 < l0 < 1).
    cells : int
        Lagrangian cells of the method of lines (graded towards the front).

    Returns
    -------
    list of (ε, error)
        The largest relative difference of l(t) over [0, t_cr + 3] (units a and 1/(κu0)).
    """
    switch = float(crossover_time(l0, 1.0, 1.0))
    times = np.linspace(0.0, switch + 3.0, 9)
    closed = front_1d(times, l0, 1.0, 1.0)
    rows = []
    for ratio in ratios:
        solution = _nutrient.full_problem(l0, ratio, float(times[-1]), times, cells=cells)
        rows.append((ratio, float(np.max(np.abs(solution.front / closed - 1.0)))))
    return rows
