"""Taber's law: growth towards an evolving target stress, its conserved quantity and rates."""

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
    _T_STAR_DOT,
    T11,
    alpha_t,
    conserved,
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
    k_target,
    rate_step,
    sigma_star0,
    stress_gap_steps,
    stretch_rate_step,
    target_t,
)
from ._point import _along, _fd_point, _simulate


# ======================================================================= Taber's law
@chapter.register("1.50d")
def taber_law() -> Derivation:
    """Taber's law: Ġ G⁻¹ = 𝔸 (T − T*), Ṫ* (T*)⁻¹ = 𝔹 (T − T*), on the material point (1.50d)."""
    t_dot = _T_STAR_DOT
    relation = _eq(
        sp.Matrix([g_dot / gamma, t_dot / sigma_star]),
        sp.Matrix([k * (T11 - sigma_star), k_target * (T11 - sigma_star)]),
    )
    return definition(
        "Taber's law with an evolving target stress",
        "1.3.4",
        relation,
        "Taber (2008, 2009), on the material point",
        note="The extraction scrambles the second equation into '−1 Ṫ*(T*) = 𝔹(T − T*)'; read as "
        "Ṫ*(T*)⁻¹ = 𝔹(T − T*), the form that makes T* = T an equilibrium of both equations.",
        assumptions=(
            "𝔸, 𝔹 fourth-order tensors with constant entries; on the material point (G = diag(g, 1, 1), "
            "T*11 = t* > 0) they act as the scalars a = k and b.",
        ),
    )


_TABER_SPACE = {
    "lambda": (0.7, 1.6),
    "ts0_over_mu": (0.2, 2.0),
    "mu": (0.3, 3.0),
    "k": (0.2, 2.0),
    "b": (0.2, 2.0),
}


def _taber_run(p: Mapping[str, float], times: np.ndarray, control: str = "displacement", value: float = 0.0):
    target = p["ts0_over_mu"] * p["mu"]
    value = p["lambda"] if control == "displacement" else value
    return _simulate(_fd_point(p["mu"]), "taber", control, value, (p["k"], p["b"]), target, p["g0"], times)


def _run_taber_conserved(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    times = np.array([0.5, 2.0, 8.0]) / (p["k"] * p["mu"])
    run = _taber_run(p, times)
    reference = p["b"] * np.log(run["g"]) - p["k"] * np.log(run["target"])
    closed = d.twin(k=p["k"], k_target=p["b"], gamma_0=p["g0"], sigma_star0=p["ts0_over_mu"] * p["mu"])
    return np.full(times.shape, closed), reference


@chapter.register("1.50e")
def taber_conserved() -> Derivation:
    """Taber's law conserves b ln g − k ln t*, so its equilibria depend on T*(0) (1.50e)."""
    s_t = target_t
    quantity = k_target * sp.log(g_t) - k * sp.log(s_t)
    rates = k_target * sp.Derivative(g_t, t) / g_t - k * sp.Derivative(s_t, t) / s_t
    value = sp.Function("C_T", real=True)(t)  # b ln g − k ln t* along the path: C_T names its value
    initial = k_target * sp.log(gamma_0) - k * sp.log(sigma_star0)
    constant = sp.Eq(sp.Derivative(value, t), 0)
    return Derivation(
        title="Taber's law: a conserved quantity, and equilibria that remember T*(0)",
        section="1.3.4",
        assumptions=("(1.50d) on the material point, t* > 0; any material, any control.",),
        steps=(
            Step(_eq(value, quantity), "C_T(t) := b ln g − k ln t* along the path", premise=True),
            Step(
                _eq(sp.Derivative(value, t), rates),
                "the chain rule: Ċ_T = b ġ/g − k ṫ*/t*",
                using=((value, quantity),),
                by=(1,),
                op="differentiate",
            ),
            growth_rate_step(),
            rate_step(_T_STAR_DOT, s_t, "ṫ* = dt*/dt along the path"),
            Step(
                constant,
                "with ġ/g = k (T11 − t*) and ṫ*/t* = b (T11 − t*) of (1.50d): b k f − k b f = 0",
                using=(
                    (sp.Derivative(value, t), rates),
                    (sp.Derivative(g_t, t), g_dot),
                    (sp.Derivative(s_t, t), _T_STAR_DOT),
                    (g_t, gamma),
                    (s_t, sigma_star),
                    (g_dot, k * (T11 - sigma_star) * gamma),
                    (_T_STAR_DOT, k_target * (T11 - sigma_star) * sigma_star),
                ),
                by=(2, 3, 4, "1.50d"),
            ),
            Step(
                _eq(value, initial),
                "so C_T keeps its initial value, g(0) = g₀, t*(0) = t*₀",
                ode=(constant, {value.subs(t, 0): initial}),
                by=(5,),
            ),
        ),
        result=sp.Eq(conserved, k_target * sp.log(gamma_0) - k * sp.log(sigma_star0)),
        printed=sp.Eq(conserved, k_target * sp.log(gamma_0) - k * sp.log(sigma_star0)),
        verdict="agrees",
        note="The chapter's claim, that the equilibrium depends on the initial target T*(0), in one line: "
        "every equilibrium (T11 = t*) lies on the curve b ln g − k ln t* = b ln g₀ − k ln t*₀, which "
        "moves with t*₀. Under load it gives g∞ in closed form (1.50f); under displacement control "
        "g∞ solves µ(α² − 1/α) = t*₀ (g∞/g₀)^{b/k} with α = λ/g∞, a different g∞ for each t*₀.",
        parameters=(
            Parameter(k, 0, _INF, meaning="growth rate k > 0"),
            Parameter(k_target, meaning="target-stress rate b (any real)"),
            Parameter.of(gamma_0),
            Parameter.of(sigma_star0),
        ),
        checks=(
            _check(
                "SciPy ODE integration of Taber's material point under displacement control "
                "(complex-step stress); "
                "b ln g − k ln t* along the path",
                _run_taber_conserved,
                {**_TABER_SPACE, "g0": (0.5, 2.0)},
                tolerance=1e-9,
            ),
        ),
    )


def _run_taber_load(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    load = p["sigma_over_mu"] * p["mu"]
    times = np.array([60.0 / (p["b"] * min(load, p["ts0_over_mu"] * p["mu"]))])
    run = _taber_run(p, times, control="load", value=load)
    closed = d.twin(
        gamma_0=p["g0"], sigma=load, sigma_star0=p["ts0_over_mu"] * p["mu"], k=p["k"], k_target=p["b"]
    )
    return closed, run["g"][-1]


@chapter.register("1.50f")
def taber_load_equilibrium() -> Derivation:
    """Taber's law under load: t* → σ and g∞ = g₀ (σ/t*₀)^{k/b}, which depends on T*(0) (1.50f)."""
    relation = sp.Eq(gamma_inf, gamma_0 * (sigma / sigma_star0) ** (k / k_target))
    return Derivation(
        title="Taber's law, load control: the equilibrium depends on the initial target",
        section="1.3.4",
        assumptions=("(1.50d) with T11 = σ > 0 prescribed, t*₀ > 0, b > 0 (so that t* → σ).",),
        steps=(
            Step(_eq(T11, sigma), "load control: the axial stress T11 = σ is prescribed", premise=True),
            Step(
                _eq(_T_STAR_DOT, k_target * (sigma - sigma_star) * sigma_star),
                "under load (1.50d) gives ṫ* = b (σ − t*) t*: logistic, t* → σ for b > 0",
                using=(
                    (_T_STAR_DOT, k_target * (T11 - sigma_star) * sigma_star),
                    (g_dot, k * (T11 - sigma_star) * gamma),
                    (T11, sigma),
                ),
                by=("1.50d", 1),
            ),
            Step(_eq(_T_STAR_DOT, 0), "the equilibrium that t* tends to: ṫ* = 0", premise=True),
            Step(
                _eq(sigma_star, sigma),
                "with t* > 0: the target reaches the load, t*(∞) = σ",
                solves=sp.Eq(_T_STAR_DOT, k_target * (sigma - sigma_star) * sigma_star),
                using=((_T_STAR_DOT, sp.S.Zero),),
                by=(2, 3),
                op="solve",
            ),
            Step(_eq(gamma, gamma_inf), "g∞: the growth stretch at that equilibrium", premise=True),
            Step(
                _eq(conserved, k_target * sp.log(gamma) - k * sp.log(sigma_star)),
                "C_T: the value of b ln g − k ln t*, the same at every time (1.50e)",
                premise=True,
            ),
            Step(
                _eq(
                    k_target * sp.log(gamma_inf) - k * sp.log(sigma),
                    k_target * sp.log(gamma_0) - k * sp.log(sigma_star0),
                ),
                "the conserved quantity (1.50e) at t → ∞ (g = g∞, t* = σ) and at t = 0",
                using=(
                    (gamma_inf, gamma),
                    (sigma, sigma_star),
                    (k_target * sp.log(gamma_0) - k * sp.log(sigma_star0), conserved),
                    (conserved, k_target * sp.log(gamma) - k * sp.log(sigma_star)),
                ),
                by=(5, 4, "1.50e", 6),
            ),
            Step(
                relation,
                "solve it for g∞",
                solves=sp.Eq(
                    k_target * sp.log(gamma_inf) - k * sp.log(sigma),
                    k_target * sp.log(gamma_0) - k * sp.log(sigma_star0),
                ),
                spot={sigma: (0.2, 3.0), sigma_star0: (0.2, 3.0)},
                by=(7,),
            ),
        ),
        result=relation,
        printed=relation,
        verdict="agrees",
        note="Growth stops (T = T* = σ) at a size set by t*₀: two tissues under the same load, differing "
        "only in their initial target, settle at different sizes, the chapter's objection to this model.",
        parameters=(
            Parameter.of(gamma_0),
            Parameter(sigma, 0, _INF, meaning="prescribed axial stress sigma > 0"),
            Parameter.of(sigma_star0),
            Parameter(k, 0, _INF, meaning="growth rate k > 0"),
            Parameter(k_target, 0, _INF, meaning="target-stress rate b > 0"),
        ),
        checks=(
            _check(
                "SciPy ODE integration of Taber's material point under load to late times (α by "
                "brentq on the "
                "complex-step stress)",
                _run_taber_load,
                # g∞/g₀ = (σ/t*₀)^{k/b} stays within a factor 10 (beyond 1000 the simulation stops)
                {
                    **_TABER_SPACE,
                    "k": (0.2, 1.0),
                    "b": (1.0, 2.0),
                    "sigma_over_mu": (0.2, 2.0),
                    "g0": (0.5, 2.0),
                },
                tolerance=1e-8,
            ),
        ),
    )


def _run_taber_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    point = _fd_point(p["mu"])
    first = abs(point.stress(p["lambda"] / p["g0"]) - p["ts0_over_mu"] * p["mu"])
    # short of the finite-time blow-up of t* that a negative b can cause (rate about |b| (t* + |f|))
    end = 0.2 / (p["k"] * p["mu"] + abs(p["b"]) * (p["ts0_over_mu"] * p["mu"] + first))
    run = _taber_run(p, np.array([end]))
    last = abs(run["stress"][-1] - run["target"][-1])
    closed = _along(
        run["sol"],
        0.0,
        end,
        lambda y: d.twin(k=p["k"], k_target=p["b"], mu=p["mu"], alpha=p["lambda"] / y[0], sigma_star=y[1]),
    )
    return closed, math.log(last / first)


@chapter.register("1.50g")
def taber_rate() -> Derivation:
    """Taber's law, displacement control: d ln|T11 − t*|/dt = −(a µ(2α² + 1/α) + b t*) (1.50g)."""
    f = f_gap
    law_prime = sp.diff(_NEO, alpha)
    rate = -(k * mu * (2 * alpha**2 + 1 / alpha) + k_target * sigma_star)
    return Derivation(
        title="Taber's law, displacement control: convergence or divergence",
        section="1.3.4",
        assumptions=("(1.50d) on the material point of (1.50a), λ prescribed.",),
        steps=(
            *stress_gap_steps("the target"),
            *gap_rate_steps(rate_step(_T_STAR_DOT, target_t, "ṫ* = dt*/dt")),
            stretch_rate_step(1, 4, 5),
            gap_in_stretch_step(3, 2),
            Step(
                _eq(_F_DOT, law_prime * alpha_dot - _T_STAR_DOT),
                "differentiated: ḟ = σ'(α) α̇ − ṫ*",
                using=(
                    (_F_DOT, sp.Derivative(f_t, t)),
                    (f_t, _NEO.subs(alpha, alpha_t) - target_t),
                    (alpha_dot, sp.Derivative(alpha_t, t)),
                    (_T_STAR_DOT, sp.Derivative(target_t, t)),
                    (alpha, alpha_t),
                ),
                by=(10, 7, 5, 6),
                op="differentiate",
            ),
            Step(
                sp.Eq(omega, rate),
                "(1.50d): ġ = k f g, ṫ* = b f t*; with λ = α g, ω = ḟ/f = −(k α σ'(α) + b t*)",
                using=(
                    (omega, _F_DOT / f),
                    (_F_DOT, law_prime * alpha_dot - _T_STAR_DOT),
                    (alpha_dot, -lambda_ * g_dot / gamma**2),
                    (g_dot, k * (T11 - sigma_star) * gamma),
                    (_T_STAR_DOT, k_target * (T11 - sigma_star) * sigma_star),
                    (T11, f + sigma_star),
                    (lambda_, alpha * gamma),
                ),
                by=(8, 11, 9, "1.50d", 3, 1),
            ),
        ),
        result=sp.Eq(omega, rate),
        printed=None,
        verdict="derived",
        note="Not printed in the chapter, which describes the outcomes in words. The chapter's three "
        "outcomes: T and T* converge (ω < 0, e.g. a, b > 0 with t* > 0) to an "
        "equilibrium on the curve of (1.50e); or they diverge, when b t* < −a µ(2α² + 1/α) (a "
        "negative b, or a compressive target with b > 0). 'Converge to different values' does not "
        "occur on one material point (equilibria have T = T*); it needs several coupled parts, as "
        "in Taber's beams.",
        parameters=(
            Parameter(k, 0, _INF, meaning="growth rate k > 0"),
            Parameter(k_target, meaning="target-stress rate b (any real)"),
            Parameter.of(mu),
            Parameter.of(alpha),
            Parameter(sigma_star, meaning="current target stress t* (any real)"),
        ),
        checks=(
            _check(
                "SciPy ODE integration of Taber's material point (complex-step stress); ln|T11 − "
                "t*| at the ends "
                "against ∫ ω(α(t), t*(t)) dt on the dense output",
                _run_taber_rate,
                {**_TABER_SPACE, "b": (-2.0, 2.0), "g0": (0.5, 2.0)},
                tolerance=1e-8,
            ),
        ),
    )
