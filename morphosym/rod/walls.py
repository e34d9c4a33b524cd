"""§1.2.4: rods growing between walls (Hookean, neo-Hookean, any W) and homeostasis."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._numeric import ArrayLike, Parameter, lambdified
from .._numeric import invert_increasing as _invert_law
from .._numeric import solve_ivp_strict as _solve_ivp
from ..symbols import (
    E,
    alpha,
    alpha_dot,
    alpha_of,
    alpha_star,
    gamma,
    gamma_dot,
    gamma_of,
    k,
    lambda_,
    mu,
    omega,
    sigma,
    sigma_of,
    sigma_prime,
    sigma_star,
    t,
    walls_modulus,
)
from ..symbols import W_of as _W_OF
from ._common import (
    HOOKE,
    LAWS,
    NEO_HOOKEAN,
    P_E,
    P_alpha,
    P_alpha_star,
    P_k,
    P_mu,
    P_sigma_star,
    P_t,
    _hooke,
    _linearised_steps,
    _neo_hookean,
    _reciprocal_rate_step,
)
from ._walls_checks import (
    _run_alpha_path,
    _run_any_law_stability,
    _run_equilibrium_limit,
    _run_equilibrium_mpmath,
    _run_equilibrium_side,
    _run_growth_direction,
    _run_stability_mpmath,
)
from .elastic import _SPLIT, _positive_root, _root_range, _root_steps

# ===================================================================== §1.2.4 elastic response


@chapter.register("1.17")
def growth_decomposition() -> Derivation:
    """The fundamental assumption of morphoelasticity, λ = α γ (1.17)."""
    relation = sp.Eq(lambda_, alpha * gamma)
    return Derivation(
        title="Decomposition of the stretch into elastic and growth parts",
        section="1.2.4",
        assumptions=("α satisfies a constitutive law H(α, σ) = 0; γ a growth law ∂tγ = G(α, γ, σ).",),
        steps=(
            Step(
                relation, "the geometric stretch is the product of elastic and growth stretch", premise=True
            ),
        ),
        result=relation,
        printed=relation,
        verdict="definition",
    )


def _walls_numeric(law: Callable[[float], Any], times: np.ndarray) -> np.ndarray:
    """σ(t) in a rod between walls, from its primitive statement.

    The growth law ∂γ/∂t = 1, γ(0) = 1 by solve_ivp; the wall constraint ∫ αγ dS0 = L0 with
    uniform stress (so uniform α): α = 1/γ; the constitutive law evaluated at that α.
    """
    times = np.asarray(times, dtype=float)
    solution = _solve_ivp(lambda _, g: [1.0], (0.0, float(times.max())), [1.0], t_eval=np.sort(times))
    return np.asarray(law(1.0 / solution.y[0]), dtype=float)


def _walls_constraint() -> tuple[Step, ...]:
    """The walls' λ = 1 and, with λ = αγ (1.17), α = 1/γ: steps 1 and 2 of the wall records."""
    return (
        Step(sp.Eq(lambda_, 1), "the walls keep the length fixed: λ = 1", premise=True),
        Step(
            sp.Eq(alpha, 1 / gamma),
            "with λ = αγ (1.17): α = 1/γ",
            solves=sp.Eq(alpha * gamma, 1),
            using=((lambda_, sp.Integer(1)),),
            by=("1.17", 1),
        ),
    )


def _walls_sigma(
    law: sp.Basic, cited: str | None = None, arranged: sp.Basic | None = None
) -> tuple[tuple[Step, ...], sp.Basic]:
    """The steps from the walls' λ = 1, λ = αγ (1.17), γ = 1 + t (1.3a) and a law σ(α) to σ(t).

    The law is a premise, or the result of the record ``cited``; with ``arranged``, the substitution
    gives σ in that arrangement and a last step factors it."""
    stress = sp.factor(sp.together(law.subs(alpha, 1 / (1 + t))))
    law_steps = (Step(sp.Eq(sigma, law), "the constitutive law", premise=True),) if cited is None else ()
    source = 3 if cited is None else cited
    substituted = stress if arranged is None else arranged
    steps = (
        *_walls_constraint(),
        *law_steps,
        Step(
            sp.Eq(sigma, substituted),
            "substitute α = 1/γ with the linear uniform growth γ = 1 + t (1.3a)"
            + ("" if arranged is None else ", in the chapter's arrangement"),
            using=((sigma, law), (alpha, 1 / gamma), (gamma, 1 + t)),
            by=(source, 2, "1.3a"),
        ),
    )
    if arranged is not None:
        steps += (
            Step(
                sp.Eq(sigma, stress),
                "the same, factored",
                using=((sigma, arranged),),
                by=(len(steps),),
            ),
        )
    return steps, stress


_WALL_TIMES = np.array([0.05, 0.3, 1.0, 3.0, 10.0, 100.0])


def _run_walls_hooke(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    reference = _walls_numeric(lambda x: _hooke(x, p["E"]), _WALL_TIMES)
    return d.twin(t=_WALL_TIMES, E=p["E"]), reference


def _run_walls_neo_hookean(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    reference = _walls_numeric(lambda x: _neo_hookean(x, p["mu"]), _WALL_TIMES)
    return d.twin(t=_WALL_TIMES, mu=p["mu"]), reference


_LATE = np.array([1e10, 1e11, 1e12])


def _run_walls_hooke_limit(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    reference = _walls_numeric(lambda x: _hooke(x, p["E"]), _LATE)
    return np.full(_LATE.shape, d.twin(E=p["E"])), reference


def _run_walls_neo_hookean_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    reference = _walls_numeric(lambda x: _neo_hookean(x, p["mu"]), _LATE) / _LATE
    return np.full(_LATE.shape, d.twin(mu=p["mu"])), reference


@chapter.register("1.18")
def walls_hooke_stress() -> Derivation:
    """Stress σ = −E t/(1 + t) in a Hookean rod growing between two walls (1.18)."""
    steps, stress = _walls_sigma(HOOKE)
    return Derivation(
        title="Rod between walls, Hookean: compressive stress",
        section="1.2.4",
        assumptions=(
            "A rod growing between two fixed walls: λ = 1.",
            "Linear uniform growth γ = 1 + t; Hooke's law σ = E(α − 1).",
        ),
        steps=steps,
        result=sp.Eq(sigma, stress),
        printed=sp.Eq(sigma, -E * t / (1 + t)),
        verdict="agrees",
        parameters=(P_t, P_E),
        checks=(
            _check(
                "SciPy ODE integration of ∂γ/∂t = 1, wall constraint α = 1/γ, Hooke's law",
                _run_walls_hooke,
                {"E": (0.1, 100.0)},
            ),
        ),
    )


@chapter.register("1.18a")
def walls_hooke_limit() -> Derivation:
    """As t → ∞ the Hookean wall stress tends to −E: finite (1.18a)."""
    _, stress = _walls_sigma(HOOKE)
    return Derivation(
        title="Rod between walls, Hookean: the stress stays finite",
        section="1.2.4",
        assumptions=("As for (1.18).",),
        steps=(
            Step(
                sp.Eq(sp.Limit(sigma_of(t), t, sp.oo), -E),
                "the limit t → ∞ of the wall stress (1.18)",
                using=((sigma_of(t), stress),),
                by=("1.18",),
                op="limit",
            ),
        ),
        result=sp.Eq(sp.Limit(sigma_of(t), t, sp.oo), -E),
        printed=sp.Eq(sp.Limit(sigma_of(t), t, sp.oo), -E),
        verdict="agrees",
        note="The chapter's point: only a finite stress −E is needed to compress an ever longer "
        "rod into the walls, an artefact of the linear law (the stretch α = 1/(1 + t) → 0 costs "
        "finite stress).",
        parameters=(P_E,),
        checks=(
            _check(
                "the primitive model (SciPy ODE integration, wall constraint, Hooke) at t = 1e10 … 1e12",
                _run_walls_hooke_limit,
                {"E": (0.1, 100.0)},
            ),
        ),
    )


def _run_law_from_energy(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    modulus = mpmath.mpf(p["mu"])

    def energy(x: Any) -> Any:
        # incompressible, free lateral faces: principal stretches (x, 1/√x, 1/√x), W = µ/2 (I1 − 3)
        return modulus / 2 * (x**2 + 2 / x - 3)

    stretches = [mpmath.mpf(p["alpha"]) * j / 4 for j in range(1, 9)]
    reference = [x * mpmath.diff(energy, x) for x in stretches]
    closed = [d.twin.mp(alpha=x, mu=modulus) for x in stretches]
    return closed, reference


_UNIAXIAL_ENERGY = mu / 2 * (alpha**2 + 2 / alpha - 3)


@chapter.register("1.18b")
def walls_neo_hookean_law() -> Derivation:
    """The neo-Hookean law σ = µ(α² − α⁻¹) behind (1.19), misprinted before it (1.18b)."""
    return Derivation(
        title="The neo-Hookean law introduced before (1.19)",
        section="1.2.4",
        assumptions=(
            "The rod is stress free in its initial configuration: σ = 0 at α = 1.",
            "The 1D law is the uniaxial Cauchy stress of an incompressible neo-Hookean solid "
            "W = µ/2 (I1 − 3) with free lateral faces (stretches α, α^(−1/2), α^(−1/2)).",
        ),
        steps=(
            Step(
                sp.Eq(sigma, alpha * sp.Derivative(_W_OF(alpha), alpha)),
                "the Cauchy stress of an incompressible rod with free lateral faces: σ = α dW/dα",
                premise=True,
            ),
            Step(
                sp.Eq(_W_OF(alpha), _UNIAXIAL_ENERGY),
                "the neo-Hookean energy µ/2 (I1 − 3) on the stretches (α, α^(−1/2), α^(−1/2))",
                premise=True,
            ),
            Step(
                sp.Eq(sigma, NEO_HOOKEAN),
                "differentiate: the law of §1.2.1 and (1.20), stress free at α = 1 (the '+' law gives 2µ)",
                using=((sigma, alpha * sp.Derivative(_W_OF(alpha), alpha)), (_W_OF(alpha), _UNIAXIAL_ENERGY)),
                by=(1, 2),
                op="differentiate",
            ),
        ),
        result=sp.Eq(sigma, NEO_HOOKEAN),
        printed=sp.Eq(sigma, mu * (alpha**2 + 1 / alpha)),
        verdict="erratum",
        note="The sentence before (1.19) gives the neo-Hookean law as σ = µ(α² + α⁻¹). The sign "
        "is wrong: §1.2.1 and (1.20) use σ = µ(α² − α⁻¹), the '+' law is not stress free at "
        "α = 1 (σ = 2µ) and it would give a tensile, not compressive, wall stress. Corrected: "
        "σ = µ(α² − α⁻¹), from which (1.19) follows.",
        parameters=(P_alpha, P_mu),
        checks=(
            _check(
                "mpmath diff of the uniaxial energy W(α) = µ/2 (α² + 2/α − 3), σ = α W′(α), 30 digits",
                _run_law_from_energy,
                {"alpha": (0.2, 3.0), "mu": (0.2, 5.0)},
                tolerance=1e-25,
                precision="mpmath",
            ),
        ),
    )


@chapter.register("1.19")
def walls_neo_hookean_stress() -> Derivation:
    """Stress σ = µ(1/(1 + t)² − (1 + t)) in a neo-Hookean rod between walls (1.19)."""
    reading = sp.Eq(sigma, mu * (1 / (1 + t) ** 2 - (t + 1)))
    steps, stress = _walls_sigma(NEO_HOOKEAN, cited="1.18b", arranged=reading.rhs)
    return Derivation(
        title="Rod between walls, neo-Hookean: compressive stress",
        section="1.2.4",
        assumptions=("As for (1.18), with the neo-Hookean law σ = µ(α² − α⁻¹) (see the erratum 1.18b).",),
        steps=steps,
        result=sp.Eq(sigma, stress),
        printed=sp.Eq(sigma, mu * (1 / (1 + t) ** 2 - t + 1)),
        reading=reading,
        verdict="ambiguous",
        note="The extraction reads σ = µ(1/(1 + t)² − t + 1), with all parentheses lost (the "
        "denominator's (1 + t) too). Read literally, − t + 1 is wrong: σ(0) = 2µ, while the rod "
        "starts stress free. Read as − (t + 1), with the parentheses the extraction drops "
        "elsewhere, it is exactly the derived σ = µ(1/(1 + t)² − (1 + t)). morphosym takes the "
        "second reading, the only one consistent with the derivation; if the PDF prints − t + 1, "
        "it is an erratum.",
        parameters=(P_t, P_mu),
        checks=(
            _check(
                "SciPy ODE integration of ∂γ/∂t = 1, wall constraint α = 1/γ, neo-Hookean law",
                _run_walls_neo_hookean,
                {"mu": (0.1, 100.0)},
            ),
        ),
    )


def _unbounded_below(result: sp.Basic, printed: sp.Basic) -> bool:
    # σ/t → −µ < 0 means σ → −∞, the chapter's claim.
    stated = printed.lhs == sp.Limit(sigma_of(t), t, sp.oo)  # the printed relation is about σ's limit
    return bool(stated and printed.rhs == -sp.oo and sp.sympify(result.rhs).is_negative)


@chapter.register("1.19a")
def walls_neo_hookean_limit() -> Derivation:
    """The neo-Hookean wall stress is unbounded: σ/t → −µ, σ → −∞ (1.19a)."""
    _, stress = _walls_sigma(NEO_HOOKEAN)
    return Derivation(
        title="Rod between walls, neo-Hookean: the stress grows without bound",
        section="1.2.4",
        assumptions=("As for (1.19).",),
        steps=(
            Step(
                sp.Eq(sp.Limit(sigma_of(t) / t, t, sp.oo), -mu),
                "the limit t → ∞ of the wall stress (1.19) over t: σ ~ −µ t, so σ → −∞",
                using=((sigma_of(t), stress),),
                by=("1.19",),
                op="limit",
            ),
        ),
        result=sp.Eq(sp.Limit(sigma_of(t) / t, t, sp.oo), -mu),
        printed=sp.Eq(sp.Limit(sigma_of(t), t, sp.oo), -sp.oo),
        verdict="agrees",
        agreement=_unbounded_below,
        note="The chapter states σ → −∞; morphosym also derives the rate, σ/t → −µ.",
        parameters=(P_mu,),
        checks=(
            _check(
                "the primitive model (SciPy ODE integration, wall constraint, neo-Hookean) σ/t at t "
                "= 1e10 … 1e12",
                _run_walls_neo_hookean_rate,
                {"mu": (0.1, 100.0)},
            ),
        ),
    )


# ------------------------------------------------------------------------- homeostasis (1.20)
_HOMEOSTASIS_SPACE = {"sigma_star_over_mu": (-30.0, 30.0), "mu": (0.2, 5.0), "k": (0.2, 5.0)}
_HOMEOSTASIS_EDGES = (
    {"sigma_star_over_mu": 1.0, "mu": 1.0, "k": 2.0},
    {"sigma_star_over_mu": -1.0, "mu": 1.0, "k": 0.5},
    {"sigma_star_over_mu": float(_SPLIT), "mu": 1.5, "k": 1.0},
)


@chapter.register("1.20")
def homeostatic_growth_law() -> Derivation:
    """Growth towards a homeostatic stress, ∂γ/∂t = kγ(σ − σ*) (1.20)."""
    law = sp.Eq(gamma_dot, k * gamma * (sigma - sigma_star))
    return Derivation(
        title="Stress-driven growth towards a homeostatic stress",
        section="1.2.4",
        assumptions=("The body grows until a target (homeostatic) stress σ* is reached.",),
        steps=(Step(law, "a growth law driven by the departure from the target stress", premise=True),),
        result=law,
        printed=law,
        verdict="definition",
    )


#: the rates as derivatives in time: steps 3 and 4 of the wall records that follow the path in time
_RATES = (
    Step(sp.Eq(alpha_dot, sp.Derivative(alpha_of(t), t)), "the rate α̇ = dα/dt", premise=True),
    Step(sp.Eq(gamma_dot, sp.Derivative(gamma_of(t), t)), "the rate γ̇ = dγ/dt", premise=True),
)
#: the two reciprocal stretches between walls, γ = 1/α: symbol, rate, function of t, name
_ALPHA = (alpha, alpha_dot, alpha_of, "α")
_GAMMA = (gamma, gamma_dot, gamma_of, "γ")
#: the equilibrium of (1.21) as the chapter defines α*
_EQUILIBRIUM = sp.Eq(alpha_star * sigma_star, mu * (alpha_star**3 - 1))
_LAW_AT_STAR = NEO_HOOKEAN.subs(alpha, alpha_star)


@chapter.register("1.21")
def homeostatic_stretch_rate() -> Derivation:
    """Evolution of the elastic stretch between walls, ∂α/∂t = k(ασ* − µ(α³ − 1)) (1.21)."""
    derivative = sp.Derivative(1 / gamma_of(t), t)
    rate = k * (alpha * sigma_star - mu * (alpha**3 - 1))
    return Derivation(
        title="Homeostasis between walls: evolution of the elastic stretch",
        section="1.2.4",
        assumptions=(
            "The rod between two walls: λ = αγ = 1, so γ = 1/α.",
            "The neo-Hookean law σ = µ(α² − α⁻¹); the growth law (1.20) with rate constant k.",
        ),
        steps=(
            *_walls_constraint(),
            *_RATES,
            Step(
                sp.Eq(derivative, -sp.Derivative(gamma_of(t), t) / gamma_of(t) ** 2),
                "chain rule for α = 1/γ",
                op="identity",
            ),
            Step(
                sp.Eq(alpha_dot, -gamma_dot / gamma**2),
                "differentiate α = 1/γ in time",
                using=(
                    (alpha_dot, sp.Derivative(alpha_of(t), t)),
                    (alpha_of(t), 1 / gamma_of(t)),
                    (derivative, -sp.Derivative(gamma_of(t), t) / gamma_of(t) ** 2),
                    (gamma_dot, sp.Derivative(gamma_of(t), t)),
                    (gamma, gamma_of(t)),
                ),
                by=(3, 2, 5, 4),
            ),
            Step(
                sp.Eq(alpha_dot, rate),
                "substitute (1.20), σ = µ(α² − 1/α) (1.18b) and γ = 1/α",
                using=(
                    (alpha_dot, -gamma_dot / gamma**2),
                    (gamma_dot, k * gamma * (sigma - sigma_star)),
                    (sigma, NEO_HOOKEAN),
                    (gamma, 1 / alpha),
                ),
                by=(6, "1.20", "1.18b", 2),
            ),
        ),
        result=sp.Eq(alpha_dot, rate),
        printed=sp.Eq(alpha_dot, alpha * sigma_star - mu * (alpha**3 - 1)),
        verdict="erratum",
        note="The printed (1.21) drops the rate constant k of (1.20): it holds only for k = 1, or "
        "with time measured in units of 1/k, which the chapter does not say. Corrected: "
        "∂α/∂t = k[ασ* − µ(α³ − 1)]. The equilibrium α* and the claims that follow do not depend "
        "on k. The extraction also drops the law's parentheses (σ = µ α2 − α−1).",
        parameters=(P_alpha, P_sigma_star, P_mu, P_k),
        checks=(
            _check(
                "path: SciPy ODE integration of (1.20) in γ against SciPy ODE integration of the "
                "derived ODE in α",
                _run_alpha_path,
                _HOMEOSTASIS_SPACE,
                extra=_HOMEOSTASIS_EDGES,
            ),
        ),
    )


def _equilibrium_cubic() -> tuple[Step, ...]:
    """From (1.21) to the cubic of the equilibrium stretch α*: the start of (1.21a)."""
    rate = k * (alpha * sigma_star - mu * (alpha**3 - 1))
    return (
        Step(sp.Eq(alpha_dot, 0), "equilibrium: the stretch no longer changes, α̇ = 0 …", premise=True),
        Step(sp.Eq(alpha, alpha_star), "… at the stretch α*", premise=True),
        Step(
            sp.Eq(rate.subs(alpha, alpha_star), 0),
            "the right-hand side of (1.21) vanishes at α*",
            using=((alpha_star, alpha), (rate, alpha_dot), (alpha_dot, sp.Integer(0))),
            by=("1.21", 1, 2),
        ),
        Step(
            sp.Eq(mu * alpha_star**3 - sigma_star * alpha_star - mu, 0),
            "divide by −k < 0: the chapter's α*σ* = µ(α*³ − 1), a cubic in α*",
            by=(3,),
        ),
    )


@chapter.register("1.21a")
def homeostatic_equilibrium() -> Derivation:
    """The equilibrium stretch α*, the positive root of α σ* = µ(α³ − 1) (1.21a)."""
    return Derivation(
        title="Homeostasis between walls: the equilibrium stretch α*",
        section="1.2.4",
        assumptions=("As for (1.21); equilibrium: the right-hand side of (1.21) vanishes.",),
        steps=_root_steps(alpha_star, sigma_star, _equilibrium_cubic()),
        result=sp.Eq(alpha_star, _positive_root(sigma_star / mu)),
        printed=sp.Eq(alpha_star * sigma_star, mu * (alpha_star**3 - 1)),
        verdict="agrees",
        note="The chapter defines α* implicitly; the closed form, valid over the whole range of "
        "σ*/µ, is derived here (hyperbolic, Cardano and trigonometric branches of the same root).",
        parameters=(P_sigma_star, P_mu),
        constraints=(_root_range(sigma_star),),
        checks=(
            _check(
                "limit t → ∞ of (1.20) in γ, SciPy ODE integration (Radau) to t = 40/(kµ)",
                _run_equilibrium_limit,
                _HOMEOSTASIS_SPACE,
                extra=_HOMEOSTASIS_EDGES,
            ),
            _check(
                "mpmath findroot of σ(α) = σ* on the neo-Hookean law, 30 digits",
                _run_equilibrium_mpmath,
                _HOMEOSTASIS_SPACE,
                tolerance=1e-25,
                precision="mpmath",
                extra=_HOMEOSTASIS_EDGES,
            ),
        ),
    )


@chapter.register("1.21b")
def homeostatic_equilibrium_side() -> Derivation:
    """σ* > 0 ⇒ α* > 1 and σ* < 0 ⇒ α* < 1: sign(α* − 1) = sign(σ*) (1.21b)."""
    law_at = _LAW_AT_STAR
    factored = mu * (alpha_star - 1) * (alpha_star**2 + alpha_star + 1) / alpha_star
    return Derivation(
        title="Homeostasis between walls: a tensile target gives α* > 1, a compressive one α* < 1",
        section="1.2.4",
        assumptions=("As for (1.21a).",),
        steps=(
            Step(_EQUILIBRIUM, "α* is the equilibrium of (1.21): α σ* = µ(α³ − 1) at α*", premise=True),
            Step(sp.Eq(sigma_star, law_at), "divide by α* > 0: the law at α* gives σ*", by=(1,)),
            Step(
                sp.Eq(sigma_star, factored),
                "the law vanishes at α = 1 (stress free): it has the factor α* − 1",
                using=((sigma_star, law_at),),
                by=(2,),
            ),
            Step(
                sp.Eq(sp.sign(alpha_star - 1), sp.sign(sigma_star)),
                "the other factors are positive: σ* has the sign of α* − 1",
                using=((sigma_star, factored),),
                by=(3,),
            ),
        ),
        result=sp.Eq(sp.sign(alpha_star - 1), sp.sign(sigma_star)),
        printed=sp.Eq(sp.sign(alpha_star - 1), sp.sign(sigma_star)),
        verdict="agrees",
        note="Transcribed from the prose: 'If σ* > 0, α* > 1 … if σ* < 0 … α* < 1'.",
        parameters=(P_sigma_star,),
        checks=(
            _check(
                "sign of α(∞) − 1 from the long-time solution of (1.20) (SciPy ODE integration, Radau)",
                _run_equilibrium_side,
                _HOMEOSTASIS_SPACE,
                extra=_HOMEOSTASIS_EDGES,
                tolerance=0.0,
            ),
        ),
    )


@chapter.register("1.21c")
def homeostatic_growth_direction() -> Derivation:
    """The rod resorbs for σ* > 0 and grows for σ* < 0, monotonically (1.21c)."""
    rate = k * (alpha * sigma_star - mu * (alpha**3 - 1))
    toward = k * mu * (alpha_star - alpha) * (alpha**2 + alpha * alpha_star + 1 / alpha_star)
    return Derivation(
        title="Homeostasis between walls: the rod grows for σ* < 0 and contracts for σ* > 0",
        section="1.2.4",
        assumptions=("As for (1.21), starting stress free: α(0) = 1.",),
        steps=(
            *_walls_constraint(),
            *_RATES,
            _reciprocal_rate_step(_GAMMA, _ALPHA, (4, 2, 3)),
            Step(_EQUILIBRIUM, "α* is the equilibrium of (1.21): α σ* = µ(α³ − 1) at α*", premise=True),
            Step(
                sp.Eq(alpha_dot, toward),
                "(1.21) with σ* = µ(α*² − 1/α*): α̇ has the sign of α* − α",
                using=((alpha_dot, rate), (sigma_star, _LAW_AT_STAR)),
                by=("1.21", 6),
            ),
            Step(
                sp.Eq(sp.sign(alpha_star - alpha), sp.sign(alpha_star - 1)),
                "from the stress-free start α(0) = 1 the path cannot cross the equilibrium α* "
                "(uniqueness of solutions): α* − α keeps its sign",
                premise=True,
            ),
            Step(
                sp.Eq(sp.sign(alpha_dot), sp.sign(sigma_star)),
                "so α̇ keeps the sign of α* − 1, that of σ* (1.21b): α → α* monotonically",
                using=(
                    (alpha_dot, toward),
                    (sp.sign(alpha_star - alpha), sp.sign(alpha_star - 1)),
                    (sp.sign(alpha_star - 1), sp.sign(sigma_star)),
                ),
                by=(7, 8, "1.21b"),
            ),
            Step(
                sp.Eq(sp.sign(gamma_dot), -sp.sign(sigma_star)),
                "γ̇ = −γ α̇/α has the opposite sign, that of −σ*",
                using=((gamma_dot, -gamma * alpha_dot / alpha), (sp.sign(alpha_dot), sp.sign(sigma_star))),
                by=(5, 9),
            ),
        ),
        result=sp.Eq(sp.sign(gamma_dot), -sp.sign(sigma_star)),
        printed=sp.Eq(sp.sign(gamma_dot), -sp.sign(sigma_star)),
        verdict="agrees",
        note="Transcribed from the prose: for a tensile target 'γ decreasing from 1 to γ* = 1/α* … "
        "the rod contracts', for a compressive one 'the rod grows until the proper compression "
        "is reached'.",
        parameters=(P_sigma_star,),
        checks=(
            _check(
                "sign of the increments of γ along the SciPy ODE integration of (1.20)",
                _run_growth_direction,
                _HOMEOSTASIS_SPACE,
                extra=_HOMEOSTASIS_EDGES,
                tolerance=0.0,
            ),
        ),
    )


@chapter.register("1.21d")
def homeostatic_stability() -> Derivation:
    """Linear stability of α*: perturbations decay at ω = −kµ(2α*² + 1/α*) < 0 (1.21d)."""
    rate = k * (alpha * sigma_star - mu * (alpha**3 - 1))
    slope = sp.diff(rate, alpha).subs(alpha, alpha_star)
    eigen = -k * mu * (2 * alpha_star**2 + 1 / alpha_star)
    return Derivation(
        title="Homeostasis between walls: α* is linearly stable",
        section="1.2.4",
        assumptions=("As for (1.21a).",),
        steps=(
            *_linearised_steps(
                rate,
                slope,
                ("linearise (1.21) about α*: δα̇ = ω δα with ω = ∂α̇/∂α at α*", "differentiate (1.21) at α*"),
                (1, "1.21"),
            ),
            Step(_EQUILIBRIUM, "α* is the equilibrium of (1.21): α σ* = µ(α³ − 1) at α*", premise=True),
            Step(
                sp.Eq(omega, eigen),
                "eliminate σ* with the equilibrium σ* = µ(α*² − 1/α*): ω < 0 for every α* > 0, stable",
                using=((omega, slope), (sigma_star, _LAW_AT_STAR)),
                by=(2, 3),
            ),
        ),
        result=sp.Eq(omega, eigen),
        printed=sp.Eq(sp.Limit(alpha_of(t), t, sp.oo), alpha_star),
        verdict="agrees",
        agreement=lambda result, printed: bool(
            printed.lhs == sp.Limit(alpha_of(t), t, sp.oo)
            and printed.rhs == alpha_star
            and sp.sympify(result.rhs).is_negative
        ),
        note="The chapter does not state the stability; it claims α 'limits to α* as t → ∞', which "
        "the negative ω confirms locally (and 1.21c globally, for the path from α = 1).",
        parameters=(P_k, P_mu, P_alpha_star),
        checks=(
            _check(
                "mpmath: α* by findroot on the law, ω by mpmath.diff of (1.20)'s rate in γ, 30 digits",
                _run_stability_mpmath,
                _HOMEOSTASIS_SPACE,
                tolerance=1e-25,
                precision="mpmath",
                extra=_HOMEOSTASIS_EDGES,
            ),
        ),
    )


@chapter.register("1.21e")
def homeostatic_any_law() -> Derivation:
    """Any increasing law σ(α) between walls: α* = σ⁻¹(σ*) attracts at ω = −k α* σ'(α*) (1.21e)."""
    law = sigma_of(alpha)
    rate = -k * alpha * (law - sigma_star)
    slope = sp.diff(rate, alpha).subs(alpha, alpha_star)
    return Derivation(
        title="Homeostasis between walls for any material: the equilibrium and its rate",
        section="1.2.4",
        assumptions=(
            "The rod between walls (γ = 1/α) with the growth law (1.20) and any uniaxial law σ(α), e.g. "
            "the uniaxial stress of a user's strain energy W; σ increasing.",
        ),
        steps=(
            *_walls_constraint(),
            *_RATES,
            _reciprocal_rate_step(_ALPHA, _GAMMA, (3, 2, 4)),
            Step(
                sp.Eq(alpha_dot, rate),
                "with (1.20) and the law σ = σ(α): α̇ = −k α (σ(α) − σ*); for µ(α² − 1/α) this is (1.21)",
                using=(
                    (alpha_dot, -alpha * gamma_dot / gamma),
                    (gamma_dot, k * gamma * (sigma - sigma_star)),
                    (sigma, law),
                ),
                by=(5, "1.20"),
            ),
            *_linearised_steps(
                rate,
                slope,
                ("linearise about an equilibrium α*: δα̇ = ω δα with ω = ∂α̇/∂α at α*", "differentiate at α*"),
                (7, 6),
            ),
            Step(
                sp.Eq(sigma_prime, sp.Derivative(sigma_of(alpha_star), alpha_star)),
                "σ'(α*), the slope of the law at α*",
                premise=True,
            ),
            Step(
                sp.Eq(sigma_of(alpha_star), sigma_star),
                "the equilibrium: the law gives the target stress at α*",
                premise=True,
            ),
            Step(
                sp.Eq(omega, -k * alpha_star * sigma_prime),
                "the term k(σ(α*) − σ*) vanishes: perturbations decay at ω < 0 for an increasing law",
                using=(
                    (omega, slope),
                    (sp.Derivative(sigma_of(alpha_star), alpha_star), sigma_prime),
                    (sigma_of(alpha_star), sigma_star),
                ),
                by=(8, 9, 10),
            ),
        ),
        result=sp.Eq(omega, -k * alpha_star * sigma_prime),
        printed=sp.Eq(omega, -k * alpha_star * sigma_prime),
        verdict="agrees",
        note="Generalises (1.21a)–(1.21d), which the chapter gives for the neo-Hookean law only: for any "
        "increasing σ(α) the equilibrium σ(α*) = σ* is unique and attracting (ω < 0); the rod "
        "package's homeostasis function evaluates it for a user's W. For µ(α² − 1/α), σ' = µ(2α + "
        "1/α²) gives (1.21d).",
        parameters=(
            P_k,
            P_alpha_star,
            Parameter.of(sigma_prime),
        ),
        checks=(
            _check(
                "mpmath: a Mooney-Rivlin rod, σ = α dW/dα by mpmath.diff; α* by findroot; ω by mpmath.diff "
                "of (1.20)'s rate in γ at 1/α*",
                _run_any_law_stability,
                {"C1": (0.1, 2.0), "C2": (0.0, 1.0), "k": (0.2, 5.0), "sigma_star_over_mu": (-5.0, 5.0)},
                tolerance=1e-25,
                precision="mpmath",
            ),
        ),
    )


# ===================================================================== public functions
_TIME = Parameter.of(t)
_MODULUS = Parameter.of(walls_modulus)


def walls_stress(t: ArrayLike, law: Any, modulus: ArrayLike | None = None) -> Any:
    """Stress in a rod growing between two walls with γ = 1 + t, for any W too, (1.18) and (1.19).

    Parameters
    ----------
    t : float or array
        Time, t >= 0.
    law : {"hooke", "neo-hookean"} or sympy.Expr
        ``"hooke"``: σ = E(α − 1), (1.18); ``"neo-hookean"``: σ = µ(α² − α⁻¹), (1.19); or a
        user's strain energy W in I1, I2 with numeric constants, whose uniaxial law (1.48) is
        used: σ(t) = σ_W(1/(1 + t)), by the same steps as (1.18).
    modulus : float or array, optional
        E for Hooke, µ for neo-Hookean; > 0. Not used with a W (its constants are in W).

    Returns
    -------
    float or ndarray
        The (compressive, negative) stress σ(t).

    Raises
    ------
    ValueError
        For an unknown law, t < 0, modulus <= 0, a modulus given with a W, a W with symbolic
        constants, or a non-finite value, naming the parameter.
    """
    if isinstance(law, sp.Basic):
        if modulus is not None:
            raise ValueError(
                "parameter 'modulus' is not used with a strain energy W (its constants are in W)"
            )
        time = _TIME.validate(t)
        stress = _walls_energy_stress(law)
        energy = _walls_energy_path(law)
        with np.errstate(all="ignore"):
            values = np.asarray(energy(1.0 / (1.0 + time)), dtype=complex)
        if not (np.all(np.isfinite(values)) and np.all(values.imag == 0)):
            raise ValueError(
                "parameter 't' takes the rod outside the domain of W (W is not finite and real at "
                "α = 1/(1 + t), e.g. past a locking stretch); choose a smaller t"
            )
        out = np.asarray(stress(time), dtype=float) + 0.0
        return float(out) if time.ndim == 0 else out
    if not isinstance(law, str) or law not in LAWS:
        raise ValueError(
            f"parameter 'law' must be one of {', '.join(map(repr, LAWS))} or a strain energy W; got {law!r}"
        )
    if modulus is None:
        raise ValueError(f"parameter 'modulus' (> 0) is required for the law {law!r}")
    time, value = _TIME.validate(t), _MODULUS.validate(modulus)
    scalar = time.ndim == 0 and value.ndim == 0
    if law == "hooke":
        out = chapter["1.18"].twin(t=time, E=value)
    else:
        out = chapter["1.19"].twin(t=time, mu=value)
    return float(out) if scalar else out


def _numeric_law(W: sp.Basic) -> sp.Expr:
    """The uniaxial law σ(α) of a strain energy with numeric constants (1.48), validated."""
    from ..theory.constitutive import numeric_uniaxial

    return numeric_uniaxial(W)[0]


@cache
def _walls_energy_path(W: sp.Basic) -> Callable[[Any], Any]:
    """W along the uniaxial path, as a function of α: for the domain check of :func:`walls_stress`."""
    from ..theory.constitutive import numeric_uniaxial

    return lambdified(alpha, numeric_uniaxial(W)[1], "numpy")


@cache
def _walls_energy_stress(W: sp.Basic) -> Callable[[Any], Any]:
    # float constants as exact rationals, so that the factor t of σ(t) survives: σ(0) = 0 exactly
    _, stress = _walls_sigma(sp.nsimplify(_numeric_law(W), rational=True))
    return lambdified(t, stress, "numpy")


@dataclass(frozen=True)
class Homeostasis:
    """The homeostatic state of a rod between walls (1.21e).

    Attributes
    ----------
    alpha_star : float
        The equilibrium elastic stretch, σ(α*) = σ*.
    gamma_star : float
        The equilibrium growth stretch, 1/α* (the walls keep λ = 1).
    rate : float
        ω = −k α* σ'(α*) < 0: perturbations decay as e^{ωt}.
    law : sympy.Expr
        The uniaxial law σ(α) used.
    """

    alpha_star: float
    gamma_star: float
    rate: float
    law: sp.Expr


def homeostasis(W: sp.Basic, sigma_star: float, k: float = 1.0) -> Homeostasis:
    """Homeostatic equilibrium of a rod of any material between walls, α* and ω (1.21e).

    Parameters
    ----------
    W : sympy.Expr
        A strain energy in I1, I2 with numeric constants (e.g. ``constitutive.mooney_rivlin(0.3,
        0.2)`` or ``constitutive.parse_energy(text)`` with values substituted).
    sigma_star : float
        Homeostatic stress σ*, any real value that the law can carry.
    k : float
        Growth rate constant of (1.20), k > 0.

    Returns
    -------
    Homeostasis
        α* by a bracketed root of the law, γ* = 1/α*, and the rate ω of (1.21e).

    Raises
    ------
    ValueError
        For a W that is not a strain energy or has symbolic constants, a non-finite σ*, k <= 0, a σ*
        that no stretch carries, or a law that does not increase at α* (no stable homeostasis).
    """
    law = _numeric_law(W)
    target = float(P_sigma_star.validate(sigma_star))
    rate_constant = float(P_k.validate(k))
    stress = lambdified(alpha, law, "math")
    slope = lambdified(alpha, sp.diff(law, alpha), "math")
    if not float(slope(1.0)) > 0:
        raise ValueError(
            "parameter 'W': its uniaxial law must increase with the stretch (it does not at alpha = 1)"
        )
    try:
        root = _invert_law(lambda x: float(stress(x)), target)
    except (ValueError, OverflowError):
        raise ValueError(
            f"parameter 'sigma_star': no positive stretch carries {target!r} on this W"
        ) from None
    steepness = float(slope(root))
    if not steepness > 0:
        raise ValueError(
            f"parameter 'W': its law does not increase at alpha* = {root:.6g} (no stable homeostasis)"
        )
    omega_ = chapter["1.21e"].twin(k=rate_constant, alpha_star=root, sigma_prime=steepness)
    return Homeostasis(alpha_star=root, gamma_star=1.0 / root, rate=omega_, law=law)


def homeostatic_stretch(sigma_star: ArrayLike, mu: ArrayLike) -> Any:
    """Equilibrium stretch α* of a neo-Hookean rod between walls, α σ* = µ(α³ − 1) (1.21a).

    Parameters
    ----------
    sigma_star : float or array
        Homeostatic (target) stress σ*, any real value.
    mu : float or array
        Neo-Hookean modulus µ > 0.

    Returns
    -------
    float or ndarray
        The real positive root α*; α* > 1 for σ* > 0, α* < 1 for σ* < 0 (1.21b).
    """
    return chapter["1.21a"].twin(sigma_star=sigma_star, mu=mu)
