"""(1.50): the Cauchy-stress growth law on a material point, displacement and load control."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import sympy as sp

from ..._checks import sampled_check as _check
from ..._derivation import Derivation, Step, chapter, definition
from ..._derivation import unevaluated_eq as _eq
from ..._numeric import Parameter
from ...symbols import G_dot_mat as _Gd
from ...symbols import G_mat as _G
from ...symbols import K_mat as _K
from ...symbols import T_mat as _T
from ...symbols import T_star_mat as _Ts
from ...symbols import (
    alpha,
    alpha_dot,
    k,
    lambda_,
    mu,
    omega,
    sigma,
    sigma_star,
    t,
)
from ._common import (
    _F_DOT,
    _INF,
    _NEO,
    T11,
    _root,
    alpha_t,
    f_gap,
    f_t,
    g_dot,
    g_t,
    gamma,
    gamma_0,
    gamma_inf,
    gap_in_stretch_step,
    gap_rate_steps,
    growth_rate_step,
    kinematic_step,
    load_growth_steps,
    sigma_inf,
    stress_gap_steps,
    stretch_rate_step,
    uniaxial_step,
)
from ._point import _along, _fd_point, _simulate

# ======================================================================= (1.50) the Cauchy law
_LAW_STEP = Step(
    _eq(g_dot, k * (T11 - sigma_star) * gamma),
    "(1.50) on G = diag(g, 1, 1) with K = k e1⊗e1 (k > 0): ġ = k (T11 − t*) g",
    premise=True,
)


def _steady_steps() -> tuple[Step, Step]:
    """A steady state of the growth, and its growth stretch g∞ (premises)."""
    return (
        Step(_eq(g_dot, 0), "a steady state of the growth: ġ = 0", premise=True),
        Step(_eq(gamma, gamma_inf), "g∞: the growth stretch at that steady state", premise=True),
    )


@chapter.register("1.50")
def cauchy_growth_law() -> Derivation:
    """The Cauchy-stress growth law Ġ = K (T − T*) G (1.50)."""
    relation = _eq(_Gd, _K * (_T - _Ts) * _G)
    return definition(
        "Growth driven by the Cauchy stress",
        "1.3.4",
        relation,
        "the growth law of Ramasubramanian and Taber (2008)",
        note="Stated. Its material-point consequences are (1.50a)–(1.50c); with an evolving target, "
        "Taber's law (1.50d)–(1.50g).",
        assumptions=("K a tensor of constant coefficients, T* the homeostatic stress.",),
    )


def _space_displacement() -> dict[str, tuple[float, float]]:
    return {"lambda": (0.5, 2.0), "sigma_star_over_mu": (-1.5, 2.0), "mu": (0.3, 3.0), "k": (0.2, 3.0)}


def _run_cauchy_equilibrium(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    target = p["sigma_star_over_mu"] * p["mu"]
    rate = p["k"] * p["mu"]  # the relaxation rate is about 3 k µ
    times = np.array([40.0 / rate])
    run = _simulate(
        _fd_point(p["mu"]), "cauchy", "displacement", p["lambda"], (p["k"], 0.0), target, 1.0, times
    )
    return d.twin(**{"lambda": p["lambda"]}, sigma_star=target, mu=p["mu"]), run["g"][-1]


def _stress_at_equilibrium(result: sp.Basic, printed: sp.Basic) -> bool:
    """The printed claim T11(∞) = t*: the law at α = λ/g∞ gives t*, at a few values (30 digits)."""
    for lam, target, modulus in (("1.3", "0.7", "2"), ("0.8", "-0.4", "0.5"), ("1", "3", "1.5")):
        lam, target, modulus = sp.Rational(lam), sp.Rational(target), sp.Rational(modulus)
        values = {lambda_: lam, sigma_star: target, mu: modulus}
        g_inf = sp.N(result.rhs.subs(values), 30)
        stress = _NEO.subs({alpha: lam / g_inf, mu: modulus})
        if abs(sp.N(stress - target, 30)) > 1e-20:
            return False
    return printed.lhs == sigma_inf and printed.rhs == sigma_star


@chapter.register("1.50a")
def cauchy_displacement_equilibrium() -> Derivation:
    """Displacement control: (1.50) brings the material point to g∞ = λ/α*(t*), T11 → t* (1.50a)."""
    root = _root(sigma_star)
    return Derivation(
        title="Cauchy law, displacement control: homeostasis",
        section="1.3.4",
        assumptions=(
            "The material point: G = diag(g, 1, 1), incompressible neo-Hookean W = µ/2 (I1 − 3), free "
            "lateral faces, total stretch λ prescribed.",
        ),
        steps=(
            _LAW_STEP,
            kinematic_step(),
            uniaxial_step(),
            *_steady_steps(),
            Step(
                _eq(T11, sigma_star),
                "ġ = k (T11 − t*) g = 0 with k, g > 0: the stress is the homeostatic stress",
                solves=_LAW_STEP.relation,
                using=((g_dot, sp.S.Zero),),
                by=(1, 4),
                op="solve",
            ),
            Step(
                _eq(_NEO, sigma_star),
                "so the elastic stretch satisfies µ(α² − 1/α) = t*",
                using=((T11, sigma_star),),
                by=(3, 6),
                op="substitute",
            ),
            Step(
                _eq(alpha, root),
                "its unique positive root α*(t*): (1.2b) with σ = t*",
                solves=sp.Eq(_NEO, sigma_star),
                by=(7, "1.2b"),
                op="solve",
            ),
            Step(
                _eq(gamma_inf, lambda_ / root),
                "α = λ/g∞ = α*(t*)",
                solves=sp.Eq(lambda_ / gamma_inf, root),
                using=((alpha, root), (gamma, gamma_inf)),
                by=(8, 5, 2),
                op="solve",
            ),
        ),
        result=sp.Eq(gamma_inf, lambda_ / root),
        printed=sp.Eq(sigma_inf, sigma_star),
        verdict="agrees",
        agreement=_stress_at_equilibrium,
        note="The chapter (after Ambrosi and Guana) reports convergence to the homeostatic stress under "
        "displacement control: T11(∞) = t*, the printed form, holds at g∞ = λ/α*(t*) for every t*, and "
        "the state is attracting for every k > 0 (1.50b). This is the rod between walls of (1.21a) with "
        "λ = 1.",
        parameters=(
            Parameter(lambda_, 0, _INF, meaning="prescribed total stretch lambda > 0"),
            Parameter(sigma_star, meaning="homeostatic stress t* (any real)"),
            Parameter.of(mu),
        ),
        checks=(
            _check(
                "SciPy ODE integration of ġ = k(T11 − t*)g to 40/(kµ), T11 from complex-step ∂W/∂A "
                "of W(A) and p from "
                "T22 = 0, α = λ/g",
                _run_cauchy_equilibrium,
                _space_displacement(),
                tolerance=1e-8,
                # the three branches of the root α*(t*): hyperbolic, Cardano, trigonometric
                extra=(
                    {"lambda": 1.2, "sigma_star_over_mu": -1.4, "mu": 1.0, "k": 1.0},
                    {"lambda": 0.8, "sigma_star_over_mu": 0.5, "mu": 2.0, "k": 0.5},
                    {"lambda": 1.5, "sigma_star_over_mu": 3.0, "mu": 0.7, "k": 2.0},
                ),
            ),
        ),
    )


def _run_cauchy_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    target = p["sigma_star_over_mu"] * p["mu"]
    point = _fd_point(p["mu"])
    end = 1.0 / (p["k"] * p["mu"])
    # a start at homeostasis has no distance to decay (ln 0): start the material off it instead
    start = 1.0 if abs(point.stress(p["lambda"]) - target) > 1e-6 * p["mu"] else 1.2
    run = _simulate(
        point, "cauchy", "displacement", p["lambda"], (p["k"], 0.0), target, start, np.array([end])
    )
    offset = [abs(point.stress(p["lambda"] / x) - target) for x in (start, run["g"][-1])]
    reference = math.log(offset[1] / offset[0])
    closed = _along(run["sol"], 0.0, end, lambda y: d.twin(k=p["k"], mu=p["mu"], alpha=p["lambda"] / y[0]))
    return closed, reference


@chapter.register("1.50b")
def cauchy_displacement_rate() -> Derivation:
    """Along every path, d ln|T11 − t*|/dt = −k µ (2α² + 1/α) < 0: homeostasis attracts (1.50b)."""
    f = f_gap  # T11 − t*
    law_prime = sp.diff(_NEO, alpha)
    return Derivation(
        title="Cauchy law, displacement control: the distance from homeostasis decays",
        section="1.3.4",
        assumptions=("The material point of (1.50a); k > 0.",),
        steps=(
            _LAW_STEP,
            *stress_gap_steps("homeostasis"),
            *gap_rate_steps(),
            stretch_rate_step(2, 5, 6),
            gap_in_stretch_step(4, 3),
            Step(
                _eq(_F_DOT, law_prime * alpha_dot),
                "differentiated (t* constant): ḟ = σ'(α) α̇",
                using=(
                    (_F_DOT, sp.Derivative(f_t, t)),
                    (f_t, _NEO.subs(alpha, alpha_t) - sigma_star),
                    (alpha_dot, sp.Derivative(alpha_t, t)),
                    (alpha, alpha_t),
                ),
                by=(10, 7, 6),
                op="differentiate",
            ),
            Step(
                sp.Eq(omega, -k * mu * (2 * alpha**2 + 1 / alpha)),
                "with ġ = k f g and λ = α g: ω = −k α σ'(α), negative for every α",
                using=(
                    (omega, _F_DOT / f),
                    (_F_DOT, law_prime * alpha_dot),
                    (alpha_dot, -lambda_ * g_dot / gamma**2),
                    (g_dot, k * (T11 - sigma_star) * gamma),
                    (T11, f + sigma_star),
                    (lambda_, alpha * gamma),
                ),
                by=(8, 11, 9, 1, 4, 2),
            ),
        ),
        result=sp.Eq(omega, -k * mu * (2 * alpha**2 + 1 / alpha)),
        printed=None,
        verdict="derived",
        note="Not printed in the chapter, which reports (after Ambrosi and Guana) the convergence to "
        "homeostasis in words. Exact, not linearised: |T11 − t*| decays monotonically at the rate "
        "ω(α(t)) < 0; at the equilibrium ω is the rate (1.21d) of the rod between walls.",
        parameters=(
            Parameter(k, 0, _INF, meaning="growth rate constant k > 0"),
            Parameter.of(mu),
            Parameter.of(alpha),
        ),
        checks=(
            _check(
                "SciPy ODE integration of the material point; ln|T11 − t*| at the ends "
                "(complex-step stress) against "
                "∫ ω(α(t)) dt by Gauss-Legendre on the dense output",
                _run_cauchy_rate,
                _space_displacement(),
                tolerance=1e-8,
            ),
        ),
    )


def _run_cauchy_load(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    load = p["sigma_over_mu"] * p["mu"]
    target = p["sigma_star_over_mu"] * p["mu"]
    times = np.array([0.3, 1.0, 2.0]) / (p["k"] * p["mu"])
    run = _simulate(_fd_point(p["mu"]), "cauchy", "load", load, (p["k"], 0.0), target, p["g0"], times)
    closed = d.twin(gamma_0=p["g0"], k=p["k"], sigma=load, sigma_star=target, t=times)
    return closed, run["g"]


@chapter.register("1.50c")
def cauchy_load_growth() -> Derivation:
    """Load control: g = g₀ e^{k(σ − t*)t}, ever-growing for σ > t*, no attracting homeostasis (1.50c)."""
    law = sp.Eq(sp.Derivative(g_t, t), k * (sigma - sigma_star) * g_t)
    solution = gamma_0 * sp.exp(k * (sigma - sigma_star) * t)
    return Derivation(
        title="Cauchy law, load control: exponential growth or decay",
        section="1.3.4",
        assumptions=("The material point of (1.50a), but the axial stress T11 = σ is prescribed.",),
        steps=(
            _LAW_STEP,
            Step(_eq(T11, sigma), "load control: the axial stress T11 = σ is prescribed", premise=True),
            growth_rate_step(),
            *load_growth_steps(
                law,
                solution,
                k * (T11 - sigma_star) * gamma,
                (T11, sigma),
                (
                    "T11 = σ whatever g (the load fixes α; growth only changes λ = α g): a linear ODE",
                    "solve the linear ODE with g(0) = g₀",
                ),
                (3, 1, 2),
                4,
            ),
        ),
        result=sp.Eq(gamma, solution),
        printed=sp.Eq(gamma, solution),
        verdict="agrees",
        note="The chapter reports an ever-growing body under prescribed load. Exactly: g grows without "
        "bound for σ > t*, resorbs to 0 for σ < t*, and is stationary only for σ = t* exactly, a state "
        "that no perturbation of the load returns to. A prescribed force instead of a Cauchy stress "
        "gives the same conclusion: the force also fixes α.",
        parameters=(
            Parameter.of(gamma_0),
            Parameter(k, 0, _INF, meaning="growth rate constant k > 0"),
            Parameter(sigma, meaning="prescribed axial stress sigma (any real)"),
            Parameter(sigma_star, meaning="homeostatic stress t* (any real)"),
            Parameter.of(t),
        ),
        checks=(
            _check(
                "SciPy ODE integration of ġ = k(T11 − t*)g with α from T11(α) = σ by brentq at "
                "every step, complex-step "
                "stress",
                _run_cauchy_load,
                {
                    "sigma_over_mu": (-1.0, 2.0),
                    "sigma_star_over_mu": (-1.0, 2.0),
                    "mu": (0.3, 3.0),
                    "k": (0.2, 2.0),
                    "g0": (0.5, 2.0),
                },
                tolerance=1e-8,
            ),
        ),
    )
