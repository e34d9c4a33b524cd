"""The growing rod of §1.2: elastic deformation, pure and tip growth, walls, homeostasis.

Each chapter result is a registered builder returning a :class:`~morphosym.Derivation`; the public
functions at the end evaluate the numeric twins of those records, so that no formula is written
twice. The independent checks start from the model's primitive statement: the growth ODE solved
with scipy (or mpmath's Taylor integrator), the constitutive law inverted by a bracketed root finder
(or mpmath's ``findroot`` at 30 digits), the wall constraint, and a Lagrangian simulation of the
moving growth zone of (1.4).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from ._derivation import Check, Derivation, Step, chapter
from ._derivation import sampled_check as _check
from ._numeric import ArrayLike, Constraint, Parameter
from ._numeric import invert_increasing as _invert_law
from ._numeric import solve_ivp_strict as _solve_ivp
from .symbols import (
    L0,
    S0,
    UNICODE_NAMES,
    E,
    G_of,
    S_a,
    a,
    alpha,
    alpha_dot,
    alpha_of,
    alpha_star,
    dl,
    dt,
    gamma,
    gamma_dot,
    gamma_i,
    gamma_of,
    gamma_prev,
    gamma_star,
    k,
    l,
    l_dot,
    l_of,
    lambda_,
    mu,
    omega,
    s,
    s_of,
    sigma,
    sigma_of,
    sigma_prime,
    sigma_star,
    step_stretch,
    t,
    t_a,
    t_i,
    t_prev,
)

__all__ = [
    "LAWS",
    "Homeostasis",
    "homeostasis",
    "homeostatic_stretch",
    "neo_hookean_stretch",
    "tip_extension_rate",
    "tip_length",
    "walls_stress",
]

# --------------------------------------------------------------------------------- the materials
#: The two 1D constitutive laws of §1.2, σ as a function of the elastic stretch α.
HOOKE = E * (alpha - 1)
NEO_HOOKEAN = mu * (alpha**2 - 1 / alpha)
LAWS = ("hooke", "neo-hookean")


@cache
def _law(name: str, module: str) -> Callable[[Any, Any], Any]:
    # lambdified on first use: lambdify at import time would pull in numpy's testing machinery
    expr, args = {"hooke": (HOOKE, (alpha, E)), "neo-hookean": (NEO_HOOKEAN, (alpha, mu))}[name]
    return sp.lambdify(args, expr, module)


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
P_E = Parameter(E, 0, _INF, meaning="Young's modulus E > 0")
P_mu = Parameter(mu, 0, _INF, meaning="neo-Hookean modulus mu > 0")
P_k = Parameter(k, 0, _INF, meaning="growth rate constant k > 0")
P_t = Parameter(t, 0, _INF, lower_open=False, meaning="time t >= 0")
P_S0 = Parameter(S0, 0, _INF, lower_open=False, meaning="reference position S0 >= 0")
P_L0 = Parameter(L0, 0, _INF, meaning="initial length L0 > 0")
P_a = Parameter(a, 0, _INF, meaning="length of the growth zone a > 0")
P_dt = Parameter(dt, 0, _INF, meaning="time step dt > 0")
P_sigma = Parameter(sigma, meaning="stress sigma (any real)")
P_sigma_star = Parameter(sigma_star, meaning="homeostatic stress sigma_star (any real)")
P_alpha = Parameter(alpha, 0, _INF, meaning="elastic stretch alpha > 0")
P_alpha_star = Parameter(alpha_star, 0, _INF, meaning="equilibrium stretch alpha_star > 0")

# ===================================================================== §1.2 geometric stretch


@chapter.register("1.1")
def geometric_stretch() -> Derivation:
    """Geometric stretch λ = ∂s/∂S0 of the rod (1.1)."""
    relation = sp.Eq(lambda_, sp.Derivative(s_of(S0), S0))
    return Derivation(
        label="1.1",
        title="Geometric stretch",
        section="1.2",
        assumptions=(
            "A rod of initial length L0; S0 is the position along it in the initial configuration "
            "and s the position in the current configuration.",
        ),
        steps=(Step(relation, "definition of the geometric stretch", premise=True),),
        result=relation,
        printed=relation,
        verdict="definition",
        note="λ > 1 is elongation, λ < 1 a reduction; λ is constant for a uniform stretch.",
    )


# ===================================================================== §1.2.1 pure elastic


def _hooke_rod_numeric(E_: float, stress: float, positions: np.ndarray) -> np.ndarray:
    """s(S0): ds/dS0 = α with α from Hooke's law inverted by brentq, s(0) = 0, by solve_ivp."""
    stretch = _invert_law(lambda x: float(_hooke(x, E_)), stress)
    positions = np.asarray(positions, dtype=float)
    solution = _solve_ivp(lambda _, y: [stretch], (0.0, positions[-1]), [0.0], t_eval=positions)
    return solution.y[0]


_HOOKE_SPACE = {"E": (0.1, 100.0), "sigma_over_E": (-0.95, 10.0), "L0": (0.1, 10.0)}


def _run_hooke_position(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stress = p["sigma_over_E"] * p["E"]
    positions = np.linspace(0.0, p["L0"], 9)[1:]
    closed = d.twin(sigma=stress, E=p["E"], S0=positions)
    return closed, _hooke_rod_numeric(p["E"], stress, positions)


@chapter.register("1.2")
def hooke_rod_position() -> Derivation:
    """Position s(S0) = (σ/E + 1) S0 in a Hookean rod under uniform stress (1.2)."""
    solved = sp.Eq(alpha, sigma / E + 1)
    return Derivation(
        label="1.2",
        title="Hookean rod: position under uniform stress",
        section="1.2.1",
        assumptions=(
            "Pure elastic deformation: the geometric stretch is the elastic stretch, λ = α.",
            "Hooke's law σ = E(α − 1) with Young's modulus E > 0; the stress σ is uniform.",
            "The end S0 = 0 stays at s = 0.",
        ),
        steps=(
            Step(sp.Eq(sigma, HOOKE), "Hooke's law for a linear material", premise=True),
            Step(solved, "solve Hooke's law for α", solves=sp.Eq(sigma, HOOKE)),
            Step(
                sp.Eq(s_of(S0), (sigma / E + 1) * S0),
                "integrate ∂s/∂S0 = λ = α from s(0) = 0 (1.1)",
                ode=(sp.Eq(sp.Derivative(s_of(S0), S0), solved.rhs), {s_of(0): 0}),
            ),
        ),
        result=sp.Eq(s, (sigma / E + 1) * S0),
        printed=sp.Eq(s, (sigma / E + 1) * S0),
        verdict="agrees",
        note="The text extraction drops the parentheses of (σ/E + 1); the printed form is "
        "otherwise as derived.",
        parameters=(P_sigma, P_E, P_S0),
        constraints=(Constraint(sigma > -E, "sigma must exceed -E (the stretch 1 + sigma/E > 0)"),),
        checks=(
            _check(
                "scipy solve_ivp of ds/dS0 = α, α from Hooke's law by brentq",
                _run_hooke_position,
                _HOOKE_SPACE,
            ),
        ),
    )


def _run_hooke_length(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stresses = p["E"] * np.linspace(-0.9, p["sigma_over_E"] + 1.0, 7)
    reference = np.array([_hooke_rod_numeric(p["E"], x, np.array([p["L0"]]))[-1] for x in stresses])
    return d.twin(sigma=stresses, E=p["E"], L0=p["L0"]), reference


@chapter.register("1.2a")
def hooke_rod_length() -> Derivation:
    """Length l = (σ/E + 1) L0 of a Hookean rod: linear in the stress (1.2a)."""
    length = (sigma / E + 1) * L0
    return Derivation(
        label="1.2a",
        title="Hookean rod: length linear in the stress",
        section="1.2.1",
        assumptions=("As for (1.2).",),
        steps=(
            Step(sp.Eq(s, (sigma / E + 1) * S0), "position in the rod (1.2)", premise=True),
            Step(sp.Eq(l, length), "the end S0 = L0 is at s = l", using=((l, length),)),
            Step(
                sp.Eq(sp.Derivative(length, sigma, 2), 0),
                "the length increases linearly with the stress",
            ),
        ),
        result=sp.Eq(l, length),
        printed=sp.Eq(l, (sigma / E + 1) * L0),
        verdict="agrees",
        parameters=(P_sigma, P_E, P_L0),
        constraints=(Constraint(sigma > -E, "sigma must exceed -E (the stretch 1 + sigma/E > 0)"),),
        checks=(
            _check(
                "scipy solve_ivp of ds/dS0 = α to S0 = L0 over a range of stresses",
                _run_hooke_length,
                _HOOKE_SPACE,
            ),
        ),
    )


# ----------------------------------------------------------- the real positive root of a cubic
_q = sp.Symbol("q", real=True)  # σ/µ, the stress in units of the modulus
_SPLIT = 3 * sp.Integer(2) ** sp.Rational(-2, 3)  # 3/∛4: the cubic's discriminant vanishes


def _root_branches(q: sp.Basic) -> tuple[sp.Basic, sp.Basic, sp.Basic]:
    """The three cancellation-free forms of the positive root of x³ − q x − 1 = 0."""
    cardano_u = (sp.Rational(1, 2) + sp.sqrt(sp.Rational(1, 4) - q**3 / 27)) ** sp.Rational(1, 3)
    hyperbolic = 2 * sp.sqrt(-q / 3) * sp.sinh(sp.asinh(3 * sp.sqrt(3) / (2 * (-q) ** sp.Rational(3, 2))) / 3)
    cardano = cardano_u + q / (3 * cardano_u)
    trigonometric = 2 * sp.sqrt(q / 3) * sp.cos(sp.acos(3 * sp.sqrt(3) / (2 * q ** sp.Rational(3, 2))) / 3)
    return hyperbolic, cardano, trigonometric


def _positive_root(q: sp.Basic) -> sp.Piecewise:
    hyperbolic, cardano, trigonometric = _root_branches(q)
    # Branch points chosen for conditioning: the hyperbolic form is exact for every q < 0 but is
    # 0·∞ as q → 0⁻; Cardano's is well conditioned on [−1, 3/∛4] (its two terms at worst cancel by
    # a factor 1.5, at q = −1); the trigonometric form takes the three-real-root regime.
    return sp.Piecewise((hyperbolic, q < -1), (cardano, q <= _SPLIT), (trigonometric, True))


def _root_range(stress: sp.Symbol) -> Constraint:
    # beyond this the hyperbolic branch's (−q)^(3/2) overflows in double precision
    name = stress.name
    return Constraint(
        sp.Abs(stress / mu) <= sp.Float(1e200),
        f"|{name}/mu| must be at most 1e200 (the closed form overflows in double precision beyond)",
    )


def _root_steps(unknown: sp.Symbol, stress: sp.Symbol, law_reason: str) -> tuple[Step, ...]:
    """Steps from σ = µ(x² − 1/x) to the closed-form positive root x(σ/µ)."""
    law = NEO_HOOKEAN.subs(alpha, unknown)
    cubic = sp.Eq(mu * unknown**3 - stress * unknown - mu, 0)
    x, q = UNICODE_NAMES[unknown], f"q = {UNICODE_NAMES[stress]}/µ"
    hyperbolic, cardano, trigonometric = _root_branches(_q)
    ratio = ((stress, _q * mu),)
    return (
        Step(sp.Eq(stress, law), law_reason, premise=True),
        Step(cubic, f"multiply by {x} > 0: a cubic in the stretch", using=((stress, law),)),
        Step(
            sp.Gt(sp.diff(law, unknown), 0, evaluate=False),
            f"the law increases strictly in {x} > 0 …",
        ),
        Step(
            sp.Eq(sp.Limit(law, unknown, 0, "+"), -sp.oo),
            f"… from −∞ at {x} → 0",
        ),
        Step(
            sp.Eq(sp.Limit(law, unknown, sp.oo), sp.oo),
            f"… to ∞: exactly one positive root {x} for every {q}",
        ),
        Step(
            sp.Eq(unknown, hyperbolic),
            f"{q} < −1: hyperbolic form of the single real root (no cancellation at large |q|)",
            solves=cubic,
            using=ratio,
            spot={_q: (-40.0, -1.0), mu: (0.2, 5.0)},
        ),
        Step(
            sp.Eq(unknown, cardano),
            f"−1 ≤ {q} ≤ 3/∛4: Cardano's formula, one real root (the terms cancel by at most 1.5×)",
            solves=cubic,
            using=ratio,
            spot={_q: (-1.0, float(_SPLIT)), mu: (0.2, 5.0)},
        ),
        Step(
            sp.Eq(unknown, trigonometric),
            f"{q} > 3/∛4: three real roots; the largest (trigonometric form) is the positive one",
            solves=cubic,
            using=ratio,
            spot={_q: (float(_SPLIT), 40.0), mu: (0.2, 5.0)},
        ),
        Step(
            sp.Eq(sp.Subs(cardano, _q, _SPLIT), sp.Subs(trigonometric, _q, _SPLIT)),
            f"the Cardano and trigonometric forms meet at {q} = 3/∛4 (both 2^(2/3))",
        ),
        Step(
            sp.Eq(unknown, _positive_root(stress / mu)),
            f"assemble the branches: the positive root over the whole range of {q}",
            solves=cubic,
            using=ratio,
            spot={_q: (-40.0, 40.0), mu: (0.2, 5.0)},
        ),
    )


_STRETCH_SPACE = {"sigma_over_mu": (-40.0, 40.0), "mu": (0.2, 5.0)}
_STRETCH_EDGES = (
    {"sigma_over_mu": 0.0, "mu": 1.0},
    {"sigma_over_mu": float(_SPLIT), "mu": 2.0},
    {"sigma_over_mu": -1e-3, "mu": 1.0},
)


def _run_stretch_brentq(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    stresses = p["mu"] * np.array([p["sigma_over_mu"], 0.5 * p["sigma_over_mu"], -p["sigma_over_mu"]])
    closed = d.twin(sigma=stresses, mu=p["mu"])
    reference = [_invert_law(lambda x: float(_neo_hookean(x, p["mu"])), x) for x in stresses]
    return closed, np.array(reference)


def _run_stretch_mpmath(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    modulus = mpmath.mpf(p["mu"])
    closed, reference = [], []
    for q in (p["sigma_over_mu"], 0.5 * p["sigma_over_mu"], -p["sigma_over_mu"]):
        stress = mpmath.mpf(q) * modulus
        reference.append(_neo_hookean_root_mp(stress, modulus))
        closed.append(d.twin.mp(sigma=stress, mu=modulus))
    return closed, reference


def _stretch_checks() -> tuple[Check, ...]:
    return (
        _check(
            "scipy brentq on the neo-Hookean law σ = µ(α² − 1/α)",
            _run_stretch_brentq,
            _STRETCH_SPACE,
            tolerance=1e-12,
            extra=_STRETCH_EDGES,
        ),
        _check(
            "mpmath findroot on the neo-Hookean law at 30 digits",
            _run_stretch_mpmath,
            _STRETCH_SPACE,
            tolerance=1e-25,
            precision="mpmath",
            extra=_STRETCH_EDGES,
        ),
    )


@chapter.register("1.2b")
def neo_hookean_rod_stretch() -> Derivation:
    """Stretch α(σ) of the neo-Hookean rod σ = µ(α² − α⁻¹): the real positive root (1.2b)."""
    return Derivation(
        label="1.2b",
        title="Neo-Hookean rod: stretch as a function of the stress",
        section="1.2.1",
        assumptions=(
            "Pure elastic deformation λ = α; the neo-Hookean law σ = µ(α² − 1/α), µ > 0.",
            "The stretch is positive: the inverse α(σ) is the real positive root.",
        ),
        steps=_root_steps(alpha, sigma, "the neo-Hookean law (§1.2.1)"),
        result=sp.Eq(alpha, _positive_root(sigma / mu)),
        printed=sp.Eq(sigma, NEO_HOOKEAN),
        verdict="agrees",
        note="The chapter prints the law; the inverse, and the rod length l = α(σ) L0, are "
        "derived here. The extraction drops the law's parentheses: σ = µ α2 − α−1.",
        parameters=(P_sigma, P_mu),
        constraints=(_root_range(sigma),),
        checks=_stretch_checks(),
    )


# ===================================================================== §1.2.2 pure growth
_GROWTH_SPACE = {"k": (0.05, 3.0), "T": (0.1, 3.0), "L0": (0.1, 10.0)}


def _pure_growth_numeric(rate: Callable[[float], float], times: np.ndarray, length: float) -> np.ndarray:
    """s(S0 = length, t) for pure growth: solve_ivp of ∂γ/∂t = G(γ), γ(0) = 1; s = ∫ γ dS0 by quad."""
    from scipy.integrate import quad

    solution = _solve_ivp(lambda _, y: [rate(y[0])], (0.0, float(times[-1])), [1.0], dense_output=True)
    growth = solution.sol
    return np.array([quad(lambda _, tt=tt: growth(tt)[0], 0.0, length)[0] for tt in times])


def _run_uniform_growth(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    times = np.linspace(0.0, p["T"], 7)
    reference = _pure_growth_numeric(lambda g: 1.0, times, 1.0)
    return d.twin(t=times), reference


def _run_uniform_position(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    times = np.linspace(0.0, p["T"], 7)
    reference = _pure_growth_numeric(lambda g: 1.0, times, p["L0"])
    return d.twin(t=times, S0=p["L0"]), reference


def _run_exponential_position(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    times = np.linspace(0.0, p["T"], 7)
    reference = _pure_growth_numeric(lambda g: p["k"] * g, times, p["L0"])
    name = "S0" if "S0" in d.twin.names else "L0"
    return d.twin(t=times, k=p["k"], **{name: p["L0"]}), reference


def _run_exponential_mpmath(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    rate, length = mpmath.mpf(p["k"]), mpmath.mpf(p["L0"])
    growth = mpmath.odefun(lambda _, g: rate * g, 0, mpmath.mpf(1))
    times = [mpmath.mpf(p["T"]) * j / 3 for j in range(1, 4)]
    reference = [mpmath.quad(lambda _, tt=tt: growth(tt), [0, length]) for tt in times]
    closed = [d.twin.mp(t=tt, k=rate, L0=length) for tt in times]
    return closed, reference


def _pure_growth_steps(law: sp.Basic, law_reason: str) -> tuple[Step, sp.Basic]:
    """The solution of ∂γ/∂t = law with γ(0) = 1, as a verified step."""
    equation = sp.Eq(sp.Derivative(gamma_of(t), t), law.subs(gamma, gamma_of(t)))
    solution = sp.dsolve(equation, gamma_of(t), ics={gamma_of(0): 1})
    step = Step(solution, law_reason, ode=(equation, {gamma_of(0): 1}))
    return step, solution.rhs


@chapter.register("1.3")
def pure_growth_law() -> Derivation:
    """The constitutive law of pure growth, ∂γ/∂t = G(γ, s, S0) (1.3)."""
    law = sp.Eq(sp.Derivative(gamma_of(t), t), G_of(gamma, s, S0))
    return Derivation(
        label="1.3",
        title="Pure growth: the growth law",
        section="1.2.2",
        assumptions=(
            "Pure growth has no elastic response: λ = γ with γ = ∂S/∂S0.",
            "γ > 1 is growth, γ < 1 shrinking or resorption.",
        ),
        steps=(Step(law, "a constitutive law for the growth stretch", premise=True),),
        result=law,
        printed=law,
        verdict="definition",
    )


@chapter.register("1.3a")
def uniform_growth_stretch() -> Derivation:
    """Uniform growth G = 1: γ(t) = 1 + t with γ(0) = 1 (1.3a)."""
    step, solution = _pure_growth_steps(sp.Integer(1), "solve ∂γ/∂t = G = 1 with γ(0) = 1")
    return Derivation(
        label="1.3a",
        title="Uniform growth: growth stretch",
        section="1.2.2",
        assumptions=("Uniform growth G = 1.", "The initial configuration is the reference: γ(0) = 1."),
        steps=(Step(sp.Eq(G_of(gamma, s, S0), 1), "uniform growth", premise=True), step),
        result=sp.Eq(gamma, solution),
        printed=sp.Eq(gamma, t),
        verdict="erratum",
        note="The chapter prints γ = t, which has γ(0) = 0: a rod of zero length at t = 0, not the "
        "initial reference configuration (γ(0) = 1, as the chapter itself requires for (1.4)). "
        "Corrected: γ = 1 + t, as the chapter uses for the same uniform growth in (1.18). γ = t "
        "holds only asymptotically, for t ≫ 1.",
        parameters=(P_t,),
        checks=(_check("scipy solve_ivp of ∂γ/∂t = 1, γ(0) = 1", _run_uniform_growth, {"T": (0.1, 10.0)}),),
    )


@chapter.register("1.3b")
def uniform_growth_position() -> Derivation:
    """Uniform growth: s(S0, t) = S0 (1 + t) and l(t) = L0 (1 + t) (1.3b)."""
    step, solution = _pure_growth_steps(sp.Integer(1), "solve ∂γ/∂t = 1 with γ(0) = 1")
    x = sp.Symbol("x", positive=True)
    position = sp.Integral(solution, (x, 0, S0))
    return Derivation(
        label="1.3b",
        title="Uniform growth: current position",
        section="1.2.2",
        assumptions=("Uniform growth G = 1, γ(0) = 1.", "Pure growth: ∂s/∂S0 = λ = γ, s(0, t) = 0."),
        steps=(
            step,
            Step(sp.Eq(s, position), "integrate ∂s/∂S0 = γ (uniform in S0) from s(0) = 0", premise=True),
            Step(sp.Eq(position, S0 * (1 + t)), "evaluate the integral"),
            Step(sp.Eq(l, L0 * (1 + t)), "the end S0 = L0", using=((l, position.subs(S0, L0)),)),
        ),
        result=sp.Eq(s, S0 * (1 + t)),
        printed=sp.Eq(s, S0 * t),
        verdict="erratum",
        note="Follows the erratum of (1.3a): the chapter prints s = S0 t (zero length at t = 0). "
        "Corrected: s = S0(1 + t), and the rod length l(t) = L0(1 + t).",
        parameters=(P_t, P_S0),
        checks=(
            _check(
                "scipy solve_ivp of ∂γ/∂t = 1, then quad of ∂s/∂S0 = γ",
                _run_uniform_position,
                {"T": (0.1, 10.0), "L0": (0.1, 10.0)},
            ),
        ),
    )


@chapter.register("1.3c")
def exponential_growth_position() -> Derivation:
    """Exponential growth G = kγ: s(S0, t) = S0 e^{kt} (1.3c)."""
    step, solution = _pure_growth_steps(k * gamma, "solve ∂γ/∂t = kγ with γ(0) = 1")
    x = sp.Symbol("x", positive=True)
    position = sp.Integral(solution, (x, 0, S0))
    return Derivation(
        label="1.3c",
        title="Exponential growth: current position",
        section="1.2.2",
        assumptions=("Exponential growth G = kγ, k > 0, γ(0) = 1.", "∂s/∂S0 = γ, s(0, t) = 0."),
        steps=(
            step,
            Step(sp.Eq(s, position), "integrate ∂s/∂S0 = γ from s(0) = 0", premise=True),
            Step(sp.Eq(position, S0 * sp.exp(k * t)), "evaluate the integral"),
        ),
        result=sp.Eq(s, S0 * sp.exp(k * t)),
        printed=sp.Eq(s, S0 * sp.exp(k * t)),
        verdict="agrees",
        parameters=(P_t, P_k, P_S0),
        checks=(
            _check(
                "scipy solve_ivp of ∂γ/∂t = kγ, then quad of ∂s/∂S0 = γ",
                _run_exponential_position,
                _GROWTH_SPACE,
            ),
        ),
    )


@chapter.register("1.3d")
def exponential_growth_length() -> Derivation:
    """Exponential growth: the rod length l(t) = L0 e^{kt} (1.3d)."""
    return Derivation(
        label="1.3d",
        title="Exponential growth: rod length",
        section="1.2.2",
        assumptions=("As for (1.3c).",),
        steps=(
            Step(sp.Eq(s, S0 * sp.exp(k * t)), "the current position (1.3c)", premise=True),
            Step(sp.Eq(l, L0 * sp.exp(k * t)), "the end S0 = L0", using=((l, L0 * sp.exp(k * t)),)),
        ),
        result=sp.Eq(l, L0 * sp.exp(k * t)),
        printed=sp.Eq(l_of(t), L0 * sp.exp(k * t)),
        verdict="agrees",
        agreement=lambda result, printed: sp.simplify(result.rhs - printed.rhs) == 0,
        parameters=(P_t, P_k, P_L0),
        checks=(
            _check(
                "scipy solve_ivp of ∂γ/∂t = kγ, then quad over the rod",
                _run_exponential_position,
                _GROWTH_SPACE,
            ),
            _check(
                "mpmath odefun (Taylor) of ∂γ/∂t = kγ and mpmath quad over the rod, 30 digits",
                _run_exponential_mpmath,
                {"k": (0.05, 2.0), "T": (0.1, 2.0), "L0": (0.1, 10.0)},
                tolerance=1e-25,
                precision="mpmath",
                draws=2,
            ),
        ),
    )


# ----------------------------------------------------------------------------- tip growth (1.4)


def _zone_overlap(lengths: np.ndarray, zone: float) -> np.ndarray:
    """Current length of each material cell inside the growth zone 0 < s < a.

    The cells are ordered from s = 0, so the part of a cell inside the zone is a prefix of it
    whatever its internal distribution of γ: this length is exact for a cell of any size.
    """
    left = np.concatenate(([0.0], np.cumsum(lengths)[:-1]))
    return np.clip(zone - left, 0.0, lengths)


def _tip_continuum(L0_: float, zone: float, rate: float, times: np.ndarray, cells: int = 48) -> np.ndarray:
    """Rod length l(t) of the moving-interface problem (1.4), ∂s/∂S0 = γ, by the method of lines.

    Lagrangian cells of S0; a cell's current length c_j = ∫ γ dS0 obeys dc_j/dt = ∫ ∂tγ dS0 =
    k × (its current length inside the zone). Integrated with solve_ivp (DOP853), the phase switch
    at l = a located by an event.
    """
    start = np.full(cells, L0_ / cells)
    end = float(times[-1])

    def outgrows(_: float, c: np.ndarray) -> float:
        return float(c.sum()) - zone

    outgrows.terminal = True  # type: ignore[attr-defined]
    options = {"rtol": 1e-12, "atol": 1e-15 * L0_, "dense_output": True}

    def rhs(_: float, c: np.ndarray) -> np.ndarray:
        return rate * _zone_overlap(c, zone)

    def inside(_: float, c: np.ndarray) -> np.ndarray:
        return rate * c  # the whole rod lies in the zone while l < a

    # The rate of l has a kink where the rod outgrows the zone (l = a): while l < a integrate the
    # smooth law of that phase and stop at l = a by an event, then restart with the zone overlap,
    # so that no step's stages straddle the kink (DOP853 lost some 1e-8 across it, unflagged).
    first = _solve_ivp(
        inside if L0_ < zone else rhs, (0.0, end), start, events=outgrows if L0_ < zone else None, **options
    )
    if first.status == 1 and first.t_events[0].size:
        switch = float(first.t_events[0][0])
        second = _solve_ivp(rhs, (switch, max(end, switch)), first.y_events[0][0], **options)
        return np.array([(first.sol(x) if x <= switch else second.sol(x)).sum() for x in times])
    return first.sol(times).sum(axis=0)


def _zone_increment(rate: float, step: float) -> float:
    """γ(Δt) − 1 for ∂γ/∂t = kγ, γ(0) = 1: the local law (1.4) solved over one step by solve_ivp."""
    solution = _solve_ivp(lambda _, h: rate * (1.0 + h), (0.0, step), [0.0], rtol=1e-13, atol=1e-20)
    return float(solution.y[0, -1])


def _tip_stepping(
    L0_: float, zone: float, rate: float, step: float, steps: int, cells: int = 48
) -> np.ndarray:
    """The chapter's discrete process: at each step, the material in the zone grows by γ(Δt).

    Returns the rod lengths l_0, …, l_n at the step times.
    """
    lengths = np.full(cells, L0_ / cells)
    increment = _zone_increment(rate, step)
    out = [lengths.sum()]
    for _ in range(steps):
        lengths = lengths + _zone_overlap(lengths, zone) * increment
        out.append(lengths.sum())
    return np.array(out)


_TIP_SPACE = {"a": (0.1, 5.0), "k": (0.1, 3.0), "L0_over_a": (1.0, 4.0), "kdt": (1e-3, 0.5)}


def _run_step_stretch(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    step = p["kdt"] / p["k"]
    before = _zone_overlap(np.full(48, p["L0_over_a"] * p["a"] / 48), p["a"])
    after = before * (1.0 + _zone_increment(p["k"], step))
    return d.twin(k=p["k"], dt=step), np.array([after.sum() / before.sum()])


def _run_step_extension(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    step = p["kdt"] / p["k"]
    lengths = _tip_stepping(p["L0_over_a"] * p["a"], p["a"], p["k"], step, 12)
    return d.twin(a=p["a"], k=p["k"], dt=step), np.diff(lengths)


def _run_tip_rate(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    L0_ = p["L0_over_a"] * p["a"]
    times = np.linspace(0.0, 3.0 / p["k"], 9)
    reference = _tip_continuum(L0_, p["a"], p["k"], times)
    return L0_ + d.twin(a=p["a"], k=p["k"]) * times, reference


_RICHARDSON = (512, 1024, 2048)


def _stepping_at(p: Mapping[str, float], steps: int) -> float:
    horizon = 2.0 / p["k"]
    return float(_tip_stepping(p["L0_over_a"] * p["a"], p["a"], p["k"], horizon / steps, steps)[-1])


def _run_tip_limit(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    coarse, middle, fine = (_stepping_at(p, n) for n in _RICHARDSON)
    first = (2 * middle - coarse, 2 * fine - middle)  # cancels the O(Δt) error
    extrapolated = (4 * first[1] - first[0]) / 3  # cancels the O(Δt²) error
    horizon = 2.0 / p["k"]
    closed = p["L0_over_a"] * p["a"] + d.twin(a=p["a"], k=p["k"]) * horizon
    return closed, extrapolated


def _tip_convergence_table(d: Derivation, p: Mapping[str, float]) -> str:
    horizon = 2.0 / p["k"]
    closed = p["L0_over_a"] * p["a"] + d.twin(a=p["a"], k=p["k"]) * horizon
    rows = [
        f"a = {p['a']:.4g}, k = {p['k']:.4g}, L0 = {p['L0_over_a'] * p['a']:.4g}, T = {horizon:.4g}",
        "steps      dt          l_discrete(T)      rel. error vs l(T) = L0 + k a T    order",
    ]
    previous = None
    for steps in (16, 32, 64, 128, 256, 512):
        length = _stepping_at(p, steps)
        error = abs(length - closed) / closed
        order = "" if previous is None else f"{math.log2(previous / error):6.3f}"
        rows.append(f"{steps:5d}  {horizon / steps:10.4e}  {length:17.12f}  {error:14.4e}      {order}")
        previous = error
    return "\n".join(rows)


@chapter.register("1.4")
def tip_growth_law() -> Derivation:
    """Exponentially growing zone: ∂γ/∂t = kγ on 0 < s < a, 0 on a < s < l (1.4)."""
    law = sp.Eq(
        sp.Derivative(gamma_of(t), t),
        sp.Piecewise((k * gamma_of(t), (s > 0) & (s < a)), (0, (s > a) & (s < l))),
    )
    return Derivation(
        label="1.4",
        title="Tip growth: the growth law",
        section="1.2.2",
        assumptions=("Growth only in a zone of current length a; ∂s/∂S0 = γ; s(S0, 0) = S0, γ(0) = 1.",),
        steps=(Step(law, "exponential growth restricted to the zone", premise=True),),
        result=law,
        printed=law,
        verdict="definition",
        note="The text says growth occurs 'towards the tip' while the formula puts the zone at "
        "0 < s < a; both describe a zone of current length a at one end of the rod (s measured "
        "from that end), and the length law (1.5b) is the same for either end. The zone is a "
        "moving interface in the material coordinate S0.",
    )


@chapter.register("1.5")
def tip_step_stretch() -> Derivation:
    """Per-step stretch of the growth zone, ∂s_{i+1}/∂s_i = e^{kΔt} (1.5)."""
    ratio = gamma_i / gamma_prev
    return Derivation(
        label="1.5",
        title="Tip growth: stretch of the zone in one time step",
        section="1.2.2",
        assumptions=(
            "The discrete process: at time t_i the zone's material has grown by γ_i = e^{k t_i}.",
            "Uniform steps: t_i − t_{i−1} = Δt.",
        ),
        steps=(
            Step(sp.Eq(gamma_i, sp.exp(k * t_i)), "growth at step i", premise=True),
            Step(sp.Eq(gamma_prev, sp.exp(k * t_prev)), "growth at step i − 1", premise=True),
            Step(
                sp.Eq(gamma_i, step_stretch * gamma_prev),
                "chain rule: ∂s_{i+1}/∂S0 = (∂s_{i+1}/∂s_i)(∂s_i/∂S0) (1.5)",
                premise=True,
            ),
            Step(
                sp.Eq(step_stretch, ratio),
                "solve for the stretch of one step",
                solves=sp.Eq(gamma_i, step_stretch * gamma_prev),
            ),
            Step(
                sp.Eq(step_stretch, sp.exp(k * dt)),
                "substitute γ_i, γ_{i−1} and t_i = t_{i−1} + Δt",
                using=(
                    (step_stretch, ratio),
                    (gamma_i, sp.exp(k * t_i)),
                    (gamma_prev, sp.exp(k * t_prev)),
                    (t_i, t_prev + dt),
                ),
            ),
        ),
        result=sp.Eq(step_stretch, sp.exp(k * dt)),
        printed=sp.Eq(step_stretch, sp.exp(k * dt)),
        verdict="agrees",
        note="The extraction scrambles the subscripts (∂s∂si+1 for ∂s_{i+1}/∂s_i). As printed, "
        "γ_i = ∂s_{i+1}/∂S0 pairs configuration s_{i+1} with growth γ_i, so ∂s_i/∂S0 = "
        "e^{k t_{i−1}}: consistent, and the ratio is e^{k(t_i − t_{i−1})} = e^{kΔt}.",
        parameters=(P_k, P_dt),
        checks=(
            _check(
                "Lagrangian cells: zone material grown over one step by solve_ivp of ∂γ/∂t = kγ",
                _run_step_stretch,
                _TIP_SPACE,
                tolerance=1e-11,
            ),
        ),
    )


@chapter.register("1.5a")
def tip_step_extension() -> Derivation:
    """Per-step extension Δl = a(e^{kΔt} − 1), the same at every step (1.5a)."""
    extension = a * (sp.exp(k * dt) - 1)
    return Derivation(
        label="1.5a",
        title="Tip growth: extension of the rod in one time step",
        section="1.2.2",
        assumptions=("The discrete process of (1.5), with the rod longer than the zone: l ≥ a.",),
        steps=(
            Step(sp.Eq(step_stretch, sp.exp(k * dt)), "stretch of the zone in one step (1.5)", premise=True),
            Step(
                sp.Eq(dl, a * step_stretch - a),
                "the zone 0 < s_i < a becomes a e^{kΔt} long; the rest is unchanged",
                premise=True,
            ),
            Step(
                sp.Eq(dl, extension),
                "substitute (1.5)",
                using=((dl, a * step_stretch - a), (step_stretch, sp.exp(k * dt))),
            ),
            Step(sp.Eq(sp.Derivative(extension, t_i), 0), "independent of the actual time t_i"),
        ),
        result=sp.Eq(dl, extension),
        printed=sp.Eq(dl, a * (sp.exp(k * dt) - 1)),
        verdict="agrees",
        note="Holds once the rod is longer than the zone (l ≥ a); before, the whole rod is in the "
        "zone and grows by the factor e^{kΔt}.",
        parameters=(P_a, P_k, P_dt),
        checks=(
            _check(
                "Lagrangian cell simulation of the discrete process, 12 steps",
                _run_step_extension,
                _TIP_SPACE,
                tolerance=1e-10,
            ),
        ),
    )


@chapter.register("1.5b")
def tip_extension_law() -> Derivation:
    """Continuum extension rate dl/dt = k a: linear growth of the rod (1.5b)."""
    x = sp.Symbol("x", positive=True)
    return Derivation(
        label="1.5b",
        title="Tip growth: the rod grows linearly, dl/dt = k a",
        section="1.2.2",
        assumptions=("Tip growth (1.4) with ∂s/∂S0 = γ, and l ≥ a.",),
        steps=(
            Step(sp.Eq(dl, a * (sp.exp(k * dt) - 1)), "extension per step (1.5a)", premise=True),
            Step(
                sp.Eq(sp.Limit(dl / dt, dt, 0), k * a),
                "the rate as Δt → 0",
                using=((dl, a * (sp.exp(k * dt) - 1)),),
            ),
            Step(
                sp.Eq(l_dot, sp.Integral(k * sp.Derivative(s_of(x), x), (x, 0, S_a))),
                "continuum: dl/dt = ∫ ∂tγ dS0 = ∫ kγ dS0 over the zone's material 0 < S0 < Sₐ, "
                "where s(Sₐ, t) = a; γ = ∂s/∂S0",
                premise=True,
            ),
            Step(
                sp.Eq(sp.Integral(k * sp.Derivative(s_of(x), x), (x, 0, S_a)), k * s_of(S_a) - k * s_of(0)),
                "fundamental theorem of calculus",
            ),
            Step(
                sp.Eq(l_dot, k * a),
                "s(Sₐ) = a at the zone boundary, s(0) = 0: the same rate, exactly, at every instant",
                using=((l_dot, k * s_of(S_a) - k * s_of(0)), (s_of(S_a), a), (s_of(0), 0)),
            ),
        ),
        result=sp.Eq(l_dot, k * a),
        printed=sp.Eq(l_dot, k * a),
        verdict="agrees",
        note="The chapter's claim: 'even though the tip is growing exponentially, the length of "
        "the rod is only increasing linearly'. True once the rod is longer than the zone (l ≥ a); "
        "before, the whole rod grows exponentially: the length across both phases is (1.5c).",
        parameters=(P_a, P_k),
        checks=(
            _check(
                "method of lines on Lagrangian cells for (1.4) with ∂s/∂S0 = γ (solve_ivp)",
                _run_tip_rate,
                _TIP_SPACE,
            ),
            _check(
                "discrete process (1.5) as Δt → 0: Richardson extrapolation of 512/1024/2048 steps",
                _run_tip_limit,
                _TIP_SPACE,
                draws=2,
                details=_tip_convergence_table,
            ),
        ),
    )


def _tip_length_closed_form() -> sp.Piecewise:
    crossing = sp.log(a / L0) / k
    return sp.Piecewise(
        (L0 * sp.exp(k * t), L0 * sp.exp(k * t) <= a),
        (sp.Max(L0, a) + k * a * (t - sp.Max(0, crossing)), True),
    )


def _run_tip_length(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    L0_ = p["L0_over_a"] * p["a"]
    times = np.linspace(0.0, p["kT"] / p["k"], 13)
    reference = _tip_continuum(L0_, p["a"], p["k"], times)
    return d.twin(t=times, L0=L0_, a=p["a"], k=p["k"]), reference


@chapter.register("1.5c")
def tip_length_both_phases() -> Derivation:
    """Rod length under tip growth across both phases: exponential, then linear at k a (1.5c)."""
    x = sp.Symbol("x", positive=True)
    velocity = sp.Eq(sp.Derivative(s_of(S0, t), t), sp.Integral(sp.Derivative(gamma_of(x, t), t), (x, 0, S0)))
    return Derivation(
        label="1.5c",
        title="Tip growth: the rod length, exponential then linear",
        section="1.2.2",
        assumptions=(
            "Tip growth (1.4) with ∂s/∂S0 = γ, s(0, t) = 0, s(S0, 0) = S0, γ(0) = 1.",
            "The rod may start shorter than the zone (L0 < a) or longer (L0 ≥ a).",
        ),
        steps=(
            Step(
                velocity, "a material point moves with the growth of all the material below it", premise=True
            ),
            Step(
                sp.Eq(l_dot, k * sp.Min(l, a)),
                "(1.4): the material below the tip that lies in the zone has current length min(l, a)",
                premise=True,
            ),
            Step(
                sp.Eq(l_of(t), L0 * sp.exp(k * t)),
                "while l < a the whole rod grows: l̇ = k l, l(0) = L0",
                ode=(sp.Eq(sp.Derivative(l_of(t), t), k * l_of(t)), {l_of(0): L0}),
            ),
            Step(
                sp.Eq(t_a, sp.log(a / L0) / k),
                "the rod outgrows the zone at l(tₐ) = a",
                solves=sp.Eq(L0 * sp.exp(k * t_a), a),
            ),
            Step(
                sp.Eq(l_of(t), a + k * a * (t - t_a)),
                "afterwards l̇ = k a from l(tₐ) = a: linear growth",
                ode=(sp.Eq(sp.Derivative(l_of(t), t), k * a), {l_of(t_a): a}),
            ),
            Step(
                sp.Eq(_tip_length_closed_form().args[1][0], a + k * a * (t - t_a)),
                "L0 < a: the second branch is the linear phase",
                using=((t_a, sp.log(a / L0) / k),),
                spot={L0: (0.1, 0.9), a: (1.0, 3.0)},
            ),
            Step(
                sp.Eq(_tip_length_closed_form().args[1][0], L0 + k * a * t),
                "L0 ≥ a (tₐ ≤ 0): the rod is linear from the start, l = L0 + k a t",
                spot={L0: (2.0, 4.0), a: (0.2, 1.9)},
            ),
        ),
        result=sp.Eq(l, _tip_length_closed_form()),
        printed=sp.Eq(l_dot, k * a),
        verdict="agrees",
        agreement=lambda result, printed: sp.diff(result.rhs.args[1][0], t) == printed.rhs,
        note="Not printed in the chapter, which states only the linear phase (1.5b): the closed "
        "form across both phases is derived here, for use as a reference solution. Its linear "
        "branch grows at the chapter's rate k a.",
        parameters=(P_t, P_L0, P_a, P_k),
        checks=(
            _check(
                "method of lines on Lagrangian cells for (1.4) with ∂s/∂S0 = γ (solve_ivp)",
                _run_tip_length,
                {"a": (0.1, 5.0), "k": (0.1, 3.0), "L0_over_a": (0.05, 4.0), "kT": (0.1, 6.0)},
                extra=(
                    {"a": 1.0, "k": 1.0, "L0_over_a": 0.2, "kT": 4.0},
                    {"a": 2.0, "k": 0.5, "L0_over_a": 1.0, "kT": 3.0},
                ),
            ),
        ),
    )


# ===================================================================== §1.2.4 elastic response


@chapter.register("1.17")
def growth_decomposition() -> Derivation:
    """The fundamental assumption of morphoelasticity, λ = α γ (1.17)."""
    relation = sp.Eq(lambda_, alpha * gamma)
    return Derivation(
        label="1.17",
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


def _walls_sigma(law: sp.Basic) -> tuple[tuple[Step, ...], sp.Basic]:
    """The steps from λ = αγ, λ = 1, γ = 1 + t and a law σ(α) to σ(t)."""
    stress = sp.factor(sp.together(law.subs(alpha, 1 / (1 + t))))
    steps = (
        Step(sp.Eq(lambda_, alpha * gamma), "decomposition (1.17)", premise=True),
        Step(sp.Eq(lambda_, 1), "the walls keep the length fixed", premise=True),
        Step(sp.Eq(gamma, 1 + t), "linear uniform growth (1.3a)", premise=True),
        Step(sp.Eq(alpha, 1 / gamma), "solve λ = αγ = 1 for α", solves=sp.Eq(alpha * gamma, 1)),
        Step(sp.Eq(sigma, law), "the constitutive law", premise=True),
        Step(
            sp.Eq(sigma, stress),
            "substitute α = 1/(1 + t)",
            using=((sigma, law), (alpha, 1 / gamma), (gamma, 1 + t)),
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
        label="1.18",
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
                "solve_ivp of ∂γ/∂t = 1, wall constraint α = 1/γ, Hooke's law",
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
        label="1.18a",
        title="Rod between walls, Hookean: the stress stays finite",
        section="1.2.4",
        assumptions=("As for (1.18).",),
        steps=(
            Step(sp.Eq(sigma_of(t), stress), "the wall stress (1.18)", premise=True),
            Step(sp.Eq(sp.Limit(stress, t, sp.oo), -E), "the limit t → ∞"),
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
                "the primitive model (solve_ivp, wall constraint, Hooke) at t = 1e10 … 1e12",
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


@chapter.register("1.18b")
def walls_neo_hookean_law() -> Derivation:
    """The neo-Hookean law σ = µ(α² − α⁻¹) behind (1.19), misprinted before it (1.18b)."""
    return Derivation(
        label="1.18b",
        title="The neo-Hookean law introduced before (1.19)",
        section="1.2.4",
        assumptions=(
            "The rod is stress free in its initial configuration: σ = 0 at α = 1.",
            "The 1D law is the uniaxial Cauchy stress of an incompressible neo-Hookean solid "
            "W = µ/2 (I1 − 3) with free lateral faces (stretches α, α^(−1/2), α^(−1/2)).",
        ),
        steps=(
            Step(sp.Eq(sigma, NEO_HOOKEAN), "the neo-Hookean law of §1.2.1 and of (1.20)", premise=True),
            Step(sp.Eq(sp.Subs(NEO_HOOKEAN, alpha, 1), 0), "stress free at α = 1"),
            Step(
                sp.Eq(alpha * sp.Derivative(mu / 2 * (alpha**2 + 2 / alpha - 3), alpha), NEO_HOOKEAN),
                "Cauchy stress σ = α dW/dα of the uniaxial energy",
            ),
            Step(
                sp.Eq(sp.Subs(mu * (alpha**2 + 1 / alpha), alpha, 1), 2 * mu),
                "the printed '+' sign gives σ = 2µ at α = 1: not stress free",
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
    steps, stress = _walls_sigma(NEO_HOOKEAN)
    reading = sp.Eq(sigma, mu * (1 / (1 + t) ** 2 - (t + 1)))
    return Derivation(
        label="1.19",
        title="Rod between walls, neo-Hookean: compressive stress",
        section="1.2.4",
        assumptions=("As for (1.18), with the neo-Hookean law σ = µ(α² − α⁻¹) (see the erratum 1.18b).",),
        steps=(*steps, Step(sp.Eq(stress, reading.rhs), "the chapter's arrangement")),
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
                "solve_ivp of ∂γ/∂t = 1, wall constraint α = 1/γ, neo-Hookean law",
                _run_walls_neo_hookean,
                {"mu": (0.1, 100.0)},
            ),
        ),
    )


def _unbounded_below(result: sp.Basic, printed: sp.Basic) -> bool:
    # σ/t → −µ < 0 means σ → −∞, the chapter's claim.
    return bool(printed.rhs == -sp.oo and sp.sympify(result.rhs).is_negative)


@chapter.register("1.19a")
def walls_neo_hookean_limit() -> Derivation:
    """The neo-Hookean wall stress is unbounded: σ/t → −µ, σ → −∞ (1.19a)."""
    _, stress = _walls_sigma(NEO_HOOKEAN)
    return Derivation(
        label="1.19a",
        title="Rod between walls, neo-Hookean: the stress grows without bound",
        section="1.2.4",
        assumptions=("As for (1.19).",),
        steps=(
            Step(sp.Eq(sigma_of(t), stress), "the wall stress (1.19)", premise=True),
            Step(sp.Eq(sp.Limit(stress, t, sp.oo), -sp.oo), "the limit t → ∞"),
            Step(sp.Eq(sp.Limit(stress / t, t, sp.oo), -mu), "at the rate σ ~ −µ t"),
        ),
        result=sp.Eq(sp.Limit(sigma_of(t) / t, t, sp.oo), -mu),
        printed=sp.Eq(sp.Limit(sigma_of(t), t, sp.oo), -sp.oo),
        verdict="agrees",
        agreement=_unbounded_below,
        note="The chapter states σ → −∞; morphosym also derives the rate, σ/t → −µ.",
        parameters=(P_mu,),
        checks=(
            _check(
                "the primitive model (solve_ivp, wall constraint, neo-Hookean) σ/t at t = 1e10 … 1e12",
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


def _away_from_zero(q: float) -> float:
    # σ* = 0 makes α* = 1 and the sign claims degenerate: keep draws at |σ*/µ| ≥ 0.01.
    return q + math.copysign(0.01, q) if q != 0 else 0.01


def _homeostasis_numeric(
    sigma_star_: float, mu_: float, k_: float, horizon: float, method: str = "DOP853"
) -> Any:
    """(1.20) itself, in γ: ∂γ/∂t = kγ(σ − σ*), σ = µ(α² − 1/α) at α = 1/γ (walls), γ(0) = 1."""

    def rhs(_: float, y: np.ndarray) -> list[float]:
        return [k_ * y[0] * (float(_neo_hookean(1.0 / y[0], mu_)) - sigma_star_)]

    return _solve_ivp(rhs, (0.0, horizon), [1.0], dense_output=True, method=method)


def _relaxation_time(p: Mapping[str, float]) -> float:
    # a time over which the path has moved most of the way (rates scale with k µ (2 + |σ*/µ|))
    return 1.0 / (p["k"] * p["mu"] * (2.0 + abs(p["sigma_star_over_mu"])))


def _run_alpha_path(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    sigma_star_ = p["sigma_star_over_mu"] * p["mu"]
    horizon = 3.0 * _relaxation_time(p)
    times = np.linspace(0.0, horizon, 10)
    primitive = _homeostasis_numeric(sigma_star_, p["mu"], p["k"], horizon)
    derived = _solve_ivp(
        lambda _, y: [d.twin(alpha=y[0], sigma_star=sigma_star_, mu=p["mu"], k=p["k"])],
        (0.0, horizon),
        [1.0],
        t_eval=times,
    )
    return derived.y[0], 1.0 / primitive.sol(times)[0]


def _run_equilibrium_limit(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    sigma_star_ = p["sigma_star_over_mu"] * p["mu"]
    horizon = 40.0 / (p["k"] * p["mu"])
    solution = _homeostasis_numeric(sigma_star_, p["mu"], p["k"], horizon, method="Radau")
    return d.twin(sigma_star=sigma_star_, mu=p["mu"]), 1.0 / solution.y[0, -1]


def _run_equilibrium_mpmath(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    modulus = mpmath.mpf(p["mu"])
    target = mpmath.mpf(p["sigma_star_over_mu"]) * modulus
    return [d.twin.mp(sigma_star=target, mu=modulus)], [_neo_hookean_root_mp(target, modulus)]


@chapter.register("1.20")
def homeostatic_growth_law() -> Derivation:
    """Growth towards a homeostatic stress, ∂γ/∂t = kγ(σ − σ*) (1.20)."""
    law = sp.Eq(gamma_dot, k * gamma * (sigma - sigma_star))
    return Derivation(
        label="1.20",
        title="Stress-driven growth towards a homeostatic stress",
        section="1.2.4",
        assumptions=("The body grows until a target (homeostatic) stress σ* is reached.",),
        steps=(Step(law, "a growth law driven by the departure from the target stress", premise=True),),
        result=law,
        printed=law,
        verdict="definition",
    )


@chapter.register("1.21")
def homeostatic_stretch_rate() -> Derivation:
    """Evolution of the elastic stretch between walls, ∂α/∂t = k(ασ* − µ(α³ − 1)) (1.21)."""
    derivative = sp.Derivative(1 / gamma_of(t), t)
    rate = k * (alpha * sigma_star - mu * (alpha**3 - 1))
    return Derivation(
        label="1.21",
        title="Homeostasis between walls: evolution of the elastic stretch",
        section="1.2.4",
        assumptions=(
            "The rod between two walls: λ = αγ = 1, so γ = 1/α.",
            "The neo-Hookean law σ = µ(α² − α⁻¹); the growth law (1.20) with rate constant k.",
        ),
        steps=(
            Step(sp.Eq(gamma_dot, k * gamma * (sigma - sigma_star)), "the growth law (1.20)", premise=True),
            Step(sp.Eq(alpha, 1 / gamma), "the wall constraint", premise=True),
            Step(
                sp.Eq(derivative, -sp.Derivative(gamma_of(t), t) / gamma_of(t) ** 2),
                "chain rule for α = 1/γ",
            ),
            Step(
                sp.Eq(alpha_dot, -gamma_dot / gamma**2),
                "the same in the rates α̇ = dα/dt, γ̇ = dγ/dt",
                using=(
                    (alpha_dot, sp.Derivative(1 / gamma_of(t), t)),
                    (gamma_dot, sp.Derivative(gamma_of(t), t)),
                    (gamma, gamma_of(t)),
                ),
            ),
            Step(
                sp.Eq(alpha_dot, rate),
                "substitute (1.20), σ = µ(α² − 1/α) and γ = 1/α",
                using=(
                    (alpha_dot, -gamma_dot / gamma**2),
                    (gamma_dot, k * gamma * (sigma - sigma_star)),
                    (sigma, NEO_HOOKEAN),
                    (gamma, 1 / alpha),
                ),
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
                "path: solve_ivp of (1.20) in γ against solve_ivp of the derived ODE in α",
                _run_alpha_path,
                _HOMEOSTASIS_SPACE,
                extra=_HOMEOSTASIS_EDGES,
            ),
        ),
    )


@chapter.register("1.21a")
def homeostatic_equilibrium() -> Derivation:
    """The equilibrium stretch α*, the positive root of α σ* = µ(α³ − 1) (1.21a)."""
    return Derivation(
        label="1.21a",
        title="Homeostasis between walls: the equilibrium stretch α*",
        section="1.2.4",
        assumptions=("As for (1.21); equilibrium: the right-hand side of (1.21) vanishes.",),
        steps=(
            Step(
                sp.Eq(alpha_star * sigma_star, mu * (alpha_star**3 - 1)),
                "equilibrium of (1.21): σ(α*) = σ* (k > 0 drops out)",
                premise=True,
            ),
            *_root_steps(alpha_star, sigma_star, "equivalently, the law at α* gives the target stress"),
        ),
        result=sp.Eq(alpha_star, _positive_root(sigma_star / mu)),
        printed=sp.Eq(alpha_star * sigma_star, mu * (alpha_star**3 - 1)),
        verdict="agrees",
        note="The chapter defines α* implicitly; the closed form, valid over the whole range of "
        "σ*/µ, is derived here (hyperbolic, Cardano and trigonometric branches of the same root).",
        parameters=(P_sigma_star, P_mu),
        constraints=(_root_range(sigma_star),),
        checks=(
            _check(
                "limit t → ∞ of (1.20) in γ, scipy solve_ivp (Radau) to t = 40/(kµ)",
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


def _run_equilibrium_side(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    q = _away_from_zero(p["sigma_star_over_mu"])
    sigma_star_ = q * p["mu"]
    horizon = 40.0 / (p["k"] * p["mu"])
    solution = _homeostasis_numeric(sigma_star_, p["mu"], p["k"], horizon, method="Radau")
    return d.twin(sigma_star=sigma_star_), np.sign(1.0 / solution.y[0, -1] - 1.0)


def _run_growth_direction(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    q = _away_from_zero(p["sigma_star_over_mu"])
    sigma_star_ = q * p["mu"]
    horizon = 3.0 * _relaxation_time({**p, "sigma_star_over_mu": q})
    solution = _homeostasis_numeric(sigma_star_, p["mu"], p["k"], horizon)
    growth = solution.sol(np.linspace(0.0, horizon, 25))[0]
    return np.full(24, d.twin(sigma_star=sigma_star_)), np.sign(np.diff(growth))


@chapter.register("1.21b")
def homeostatic_equilibrium_side() -> Derivation:
    """σ* > 0 ⇒ α* > 1 and σ* < 0 ⇒ α* < 1: sign(α* − 1) = sign(σ*) (1.21b)."""
    law_at = NEO_HOOKEAN.subs(alpha, alpha_star)
    return Derivation(
        label="1.21b",
        title="Homeostasis between walls: a tensile target gives α* > 1, a compressive one α* < 1",
        section="1.2.4",
        assumptions=("As for (1.21a).",),
        steps=(
            Step(sp.Eq(sigma_star, law_at), "equilibrium: the law at α* gives σ*", premise=True),
            Step(sp.Eq(sp.Subs(NEO_HOOKEAN, alpha, 1), 0), "the law vanishes at α = 1 (stress free)"),
            Step(sp.Gt(sp.diff(law_at, alpha_star), 0, evaluate=False), "and increases strictly"),
        ),
        result=sp.Eq(sp.sign(alpha_star - 1), sp.sign(sigma_star)),
        printed=sp.Eq(sp.sign(alpha_star - 1), sp.sign(sigma_star)),
        verdict="agrees",
        note="Transcribed from the prose: 'If σ* > 0, α* > 1 … if σ* < 0 … α* < 1'.",
        parameters=(P_sigma_star,),
        checks=(
            _check(
                "sign of α(∞) − 1 from the long-time solution of (1.20) (solve_ivp, Radau)",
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
    rate_at_start = sp.Subs(k * (alpha * sigma_star - mu * (alpha**3 - 1)), alpha, 1)
    return Derivation(
        label="1.21c",
        title="Homeostasis between walls: the rod grows for σ* < 0 and contracts for σ* > 0",
        section="1.2.4",
        assumptions=("As for (1.21), starting stress free: α(0) = 1.",),
        steps=(
            Step(sp.Eq(rate_at_start, k * sigma_star), "at t = 0, α̇ = kσ*: α moves towards α*"),
            Step(
                sp.Eq(alpha_dot, k * (alpha * sigma_star - mu * (alpha**3 - 1))),
                "(1.21) has the single positive equilibrium α*, which a path from α = 1 cannot cross "
                "(uniqueness of solutions): α̇ keeps the sign of σ* and α → α* monotonically",
                premise=True,
            ),
            Step(
                sp.Eq(sp.Derivative(1 / alpha_of(t), t), -sp.Derivative(alpha_of(t), t) / alpha_of(t) ** 2),
                "γ = 1/α: γ̇ = −α̇/α² has the opposite sign of α̇",
            ),
            Step(sp.Eq(gamma_star, 1 / alpha_star), "γ tends to γ* = 1/α*", premise=True),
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
                "sign of the increments of γ along the solve_ivp solution of (1.20)",
                _run_growth_direction,
                _HOMEOSTASIS_SPACE,
                extra=_HOMEOSTASIS_EDGES,
                tolerance=0.0,
            ),
        ),
    )


def _run_stability_mpmath(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    modulus, rate = mpmath.mpf(p["mu"]), mpmath.mpf(p["k"])
    target = mpmath.mpf(p["sigma_star_over_mu"]) * modulus
    root = _neo_hookean_root_mp(target, modulus)

    def growth_rhs(g: Any) -> Any:  # (1.20) in γ between walls
        return rate * g * (_neo_hookean_mp(1 / g, modulus) - target)

    eigenvalue = mpmath.diff(growth_rhs, 1 / root)
    return [d.twin.mp(k=rate, mu=modulus, alpha_star=root)], [eigenvalue]


@chapter.register("1.21d")
def homeostatic_stability() -> Derivation:
    """Linear stability of α*: perturbations decay at ω = −kµ(2α*² + 1/α*) < 0 (1.21d)."""
    rate = k * (alpha * sigma_star - mu * (alpha**3 - 1))
    slope = sp.diff(rate, alpha).subs(alpha, alpha_star)
    eigen = -k * mu * (2 * alpha_star**2 + 1 / alpha_star)
    return Derivation(
        label="1.21d",
        title="Homeostasis between walls: α* is linearly stable",
        section="1.2.4",
        assumptions=("As for (1.21a).",),
        steps=(
            Step(sp.Eq(alpha_dot, rate), "(1.21), with the rate constant k", premise=True),
            Step(
                sp.Eq(omega, sp.Subs(sp.Derivative(rate, alpha), alpha, alpha_star)),
                "linearise about α*: δα̇ = ω δα with ω = ∂α̇/∂α at α*",
                premise=True,
            ),
            Step(sp.Eq(sp.Subs(sp.Derivative(rate, alpha), alpha, alpha_star), slope), "differentiate"),
            Step(
                sp.Eq(omega, eigen),
                "eliminate σ* with the equilibrium σ* = µ(α*² − 1/α*)",
                using=((omega, slope), (sigma_star, NEO_HOOKEAN.subs(alpha, alpha_star))),
            ),
            Step(sp.Lt(eigen, 0, evaluate=False), "negative for every α* > 0: stable"),
        ),
        result=sp.Eq(omega, eigen),
        printed=sp.Eq(sp.Limit(alpha_of(t), t, sp.oo), alpha_star),
        verdict="agrees",
        agreement=lambda result, printed: bool(sp.sympify(result.rhs).is_negative),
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


def _mooney_uniaxial_mp(c1: Any, c2: Any) -> Callable[[Any], Any]:
    """σ(α) of a Mooney–Rivlin rod by virtual work, σ = α dW/dα along A = diag(α, α^−½, α^−½)."""

    def energy(x: Any) -> Any:
        return c1 * (x**2 + 2 / x - 3) + c2 * (2 * x + 1 / x**2 - 3)

    return lambda x: x * mpmath.diff(energy, x)


def _run_any_law_stability(d: Derivation, p: Mapping[str, float]) -> tuple[Any, Any]:
    c1, c2, rate = (mpmath.mpf(p[n]) for n in ("C1", "C2", "k"))
    law = _mooney_uniaxial_mp(c1, c2)
    target = mpmath.mpf(p["sigma_star_over_mu"]) * 2 * (c1 + c2)
    guess = _invert_law(lambda x: float(law(mpmath.mpf(x))), float(target))
    root = mpmath.findroot(lambda x: law(x) - target, mpmath.mpf(guess))

    def growth_rhs(g: Any) -> Any:  # (1.20) in γ between walls, α = 1/γ
        return rate * g * (law(1 / g) - target)

    eigenvalue = mpmath.diff(growth_rhs, 1 / root)
    return [d.twin.mp(k=rate, alpha_star=root, sigma_prime=mpmath.diff(law, root))], [eigenvalue]


@chapter.register("1.21e")
def homeostatic_any_law() -> Derivation:
    """Any increasing law σ(α) between walls: α* = σ⁻¹(σ*) attracts at ω = −k α* σ'(α*) (1.21e)."""
    law = sigma_of(alpha)
    rate = -k * alpha * (law - sigma_star)
    slope = sp.diff(rate, alpha).subs(alpha, alpha_star)
    return Derivation(
        label="1.21e",
        title="Homeostasis between walls for any material: the equilibrium and its rate",
        section="1.2.4",
        assumptions=(
            "The rod between walls (γ = 1/α) with the growth law (1.20) and any uniaxial law σ(α), e.g. "
            "constitutive.uniaxial_stress(W) of a user's strain energy; σ increasing.",
        ),
        steps=(
            Step(sp.Eq(alpha_dot, -alpha * gamma_dot / gamma), "α = 1/γ: α̇ = −α γ̇/γ", premise=True),
            Step(
                sp.Eq(-alpha * gamma_dot / gamma, rate),
                "with (1.20): α̇ = −k α (σ(α) − σ*); for µ(α² − 1/α) this is (1.21)",
                using=((gamma_dot, k * gamma * (law - sigma_star)),),
            ),
            Step(
                sp.Eq(sp.Subs(sp.Derivative(rate, alpha), alpha, alpha_star), slope),
                "linearise about an equilibrium α*, where σ(α*) = σ*",
            ),
            Step(
                sp.Eq(
                    slope.subs(sp.Derivative(sigma_of(alpha_star), alpha_star), sigma_prime),
                    -k * alpha_star * sigma_prime,
                ),
                "the first term vanishes at σ(α*) = σ*; σ'(α*) the slope of the law",
                using=((sigma_of(alpha_star), sigma_star),),
            ),
        ),
        result=sp.Eq(omega, -k * alpha_star * sigma_prime),
        printed=sp.Eq(omega, -k * alpha_star * sigma_prime),
        verdict="agrees",
        note="Generalises (1.21a)–(1.21d), which the chapter gives for the neo-Hookean law only: for any "
        "increasing σ(α) the equilibrium σ(α*) = σ* is unique and attracting (ω < 0); rod.homeostasis(W, "
        "sigma_star, k) evaluates it for a user's W. For µ(α² − 1/α), σ' = µ(2α + 1/α²) gives (1.21d).",
        parameters=(
            P_k,
            P_alpha_star,
            Parameter(sigma_prime, 0, _INF, meaning="slope of the law at alpha_star > 0"),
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
_TIME = Parameter(sp.Symbol("t", nonnegative=True), 0, _INF, lower_open=False, meaning="time t >= 0")
_MODULUS = Parameter(
    sp.Symbol("modulus", positive=True), 0, _INF, meaning="E for 'hooke', mu for 'neo-hookean', > 0"
)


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
        out = np.asarray(stress(time), dtype=float) + 0.0
        return float(out) if time.ndim == 0 else out
    if law not in LAWS:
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
    from .constitutive import numeric_uniaxial

    return numeric_uniaxial(W)[0]


def _walls_energy_stress(W: sp.Basic) -> Callable[[Any], Any]:
    # float constants as exact rationals, so that the factor t of σ(t) survives: σ(0) = 0 exactly
    _, stress = _walls_sigma(sp.nsimplify(_numeric_law(W), rational=True))
    return sp.lambdify(t, stress, "numpy")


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
    stress = sp.lambdify(alpha, law, "math")
    slope = sp.lambdify(alpha, sp.diff(law, alpha), "math")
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


def neo_hookean_stretch(sigma: ArrayLike, mu: ArrayLike) -> Any:
    """Stretch α(σ) of the neo-Hookean rod σ = µ(α² − α⁻¹), the real positive root (1.2b).

    Parameters
    ----------
    sigma : float or array
        Stress, any real value.
    mu : float or array
        Modulus µ > 0.

    Returns
    -------
    float or ndarray
        α > 0 with µ(α² − 1/α) = σ.
    """
    return chapter["1.2b"].twin(sigma=sigma, mu=mu)


def tip_length(t: ArrayLike, L0: ArrayLike, a: ArrayLike, k: ArrayLike) -> Any:
    """Length l(t) of a rod growing in a zone of length a, across both phases (1.5c).

    Parameters
    ----------
    t : float or array
        Time, t >= 0.
    L0 : float or array
        Initial length, L0 > 0 (shorter or longer than the zone).
    a : float or array
        Current length of the growth zone, a > 0.
    k : float or array
        Exponential growth rate in the zone, k > 0.

    Returns
    -------
    float or ndarray
        l = L0 e^{kt} while l <= a, then growth at the constant rate k a (1.5b).
    """
    return chapter["1.5c"].twin(t=t, L0=L0, a=a, k=k)


def tip_extension_rate(a: ArrayLike, k: ArrayLike) -> Any:
    """Rate of extension dl/dt = k a of a rod with a growing zone of length a (1.5b).

    Parameters
    ----------
    a : float or array
        Current length of the growth zone, a > 0.
    k : float or array
        Exponential growth rate in the zone, k > 0.

    Returns
    -------
    float or ndarray
        dl/dt, valid once the rod is longer than the zone (l >= a); before, l = L0 e^{kt}.
    """
    return chapter["1.5b"].twin(a=a, k=k)
